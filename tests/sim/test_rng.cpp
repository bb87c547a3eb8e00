// The one deterministic generator of the simulator (sim/rng.hpp): the splitmix64 reference
// sequence, the derived stream seeds, and the distributions it draws.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "walkvio/sim/rng.hpp"

namespace walkvio::sim {
namespace {

TEST(Rng, MatchesTheSplitmix64ReferenceSequence) {
  // First outputs of the reference splitmix64.c for seed 0 (portable across standard libraries).
  Rng rng(0);
  EXPECT_EQ(rng.nextU64(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(rng.nextU64(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(rng.nextU64(), 0x06C45D188009454FULL);
  Rng bounded(42);
  for (int i = 0; i < 1000; ++i) {
    const int k = bounded.uniformInt(-3, 5);
    EXPECT_GE(k, -3);
    EXPECT_LE(k, 5);
    const double u = bounded.uniform();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(Rng, IsDeterministicAndWellDistributed) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.nextU64();
    ASSERT_EQ(x, b.nextU64());
    ASSERT_NE(x, c.nextU64());
  }
  EXPECT_NE(deriveSeed(7, "imu"), deriveSeed(7, "gait_timing"));
  EXPECT_NE(deriveSeed(7, "imu"), deriveSeed(8, "imu"));
  EXPECT_EQ(deriveSeed(7, "imu"), deriveSeed(7, "imu"));

  Rng r(123);
  constexpr int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
  }
  // 5-sigma bounds of the sample statistics: sd(mean u) = 0.29/sqrt(n), sd(mean z) = 1/sqrt(n),
  // sd(mean z^2) = sqrt(2/n).
  EXPECT_NEAR(su / n, 0.5, 5 * 0.29 / std::sqrt(n));
  EXPECT_NEAR(sn / n, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(sn2 / n, 1.0, 5 * std::sqrt(2.0 / n));
}

TEST(Rng, ForkIsSeededByTheNextDraw) {
  Rng a(9);
  Rng b(9);
  Rng child = a.fork();
  Rng expected(b.nextU64());
  for (int i = 0; i < 10; ++i) ASSERT_EQ(child.nextU64(), expected.nextU64());
  EXPECT_EQ(a.nextU64(), b.nextU64());
}

}  // namespace
}  // namespace walkvio::sim
