#include <gtest/gtest.h>

#include <cmath>

#include "walkvio/eval/statistics.hpp"

namespace walkvio::eval {
namespace {

TEST(Statistics, MatchesHandComputedValues) {
  const Statistics s = computeStatistics({3.0, 1.0, 4.0, 2.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);  // even count: mean of the middle two
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(30.0 / 4.0));
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));  // population std
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_EQ(s.num_samples, 4U);
  EXPECT_DOUBLE_EQ(computeStatistics({5.0, 1.0, 3.0}).median, 3.0);
}

TEST(Statistics, EmptyInputIsAllZero) {
  const Statistics s = computeStatistics({});
  EXPECT_EQ(s.num_samples, 0U);
  EXPECT_EQ(s.rmse, 0.0);
}

}  // namespace
}  // namespace walkvio::eval
