#include <gtest/gtest.h>

#include "walkvio/core/time.hpp"

namespace walkvio {
namespace {

TEST(ParseSecondsToNs, ExactForLongDecimalUnixStamps) {
  EXPECT_EQ(parseSecondsToNs("1403638158.1950969696"), TimeNs{1403638158195096970});
  EXPECT_EQ(parseSecondsToNs("1403638158.195096969"), TimeNs{1403638158195096969});
  EXPECT_EQ(parseSecondsToNs("0.5"), TimeNs{500000000});
  EXPECT_EQ(parseSecondsToNs("12"), TimeNs{12000000000});
  EXPECT_EQ(parseSecondsToNs(".25"), TimeNs{250000000});
  EXPECT_EQ(parseSecondsToNs("-1.5"), TimeNs{-1500000000});
}

TEST(ParseSecondsToNs, ExponentNotationGoesThroughDouble) {
  EXPECT_EQ(parseSecondsToNs("1.5e1"), TimeNs{15000000000});
  const auto t = parseSecondsToNs("1.403638128940097094e+09");
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(static_cast<double>(*t), 1403638128940097094.0, 300.0);  // double ulp ~ 240 ns
}

TEST(ParseSecondsToNs, RejectsGarbage) {
  EXPECT_FALSE(parseSecondsToNs(""));
  EXPECT_FALSE(parseSecondsToNs("."));
  EXPECT_FALSE(parseSecondsToNs("abc"));
  EXPECT_FALSE(parseSecondsToNs("1.2.3"));
  EXPECT_FALSE(parseSecondsToNs("12x"));
  EXPECT_FALSE(parseSecondsToNs("nan"));
  EXPECT_FALSE(parseSecondsToNs("1e400"));
  EXPECT_FALSE(parseSecondsToNs("99999999999999999999"));
}

TEST(FormatNsAsSeconds, RoundTripsExactly) {
  for (const TimeNs t : {TimeNs{0}, TimeNs{1}, TimeNs{1403638158195096970}, TimeNs{-1500000000}}) {
    EXPECT_EQ(parseSecondsToNs(formatNsAsSeconds(t)), t) << formatNsAsSeconds(t);
  }
  EXPECT_EQ(formatNsAsSeconds(1500000000), "1.500000000");
  EXPECT_EQ(formatNsAsSeconds(-5), "-0.000000005");
}

}  // namespace
}  // namespace walkvio
