// The trot schedule: timing of both profiles, support, jitter by seed,
// the phase's derivatives.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "test_motion_support.hpp"
#include "walkvio/core/types.hpp"
#include "walkvio/sim/gait.hpp"

namespace walkvio::sim {
namespace {

constexpr int kLF = 0, kRF = 1, kLH = 2, kRH = 3;

std::vector<TimeNs> touchdowns(const GaitSchedule& g, int leg) {
  std::vector<TimeNs> out;
  for (const auto& s : g.stances(leg)) {
    if (s.hasTouchdown()) out.push_back(s.touchdown_ns);
  }
  return out;
}

TEST(MotionGait, SmallProfileTouchesDownEvery275ms) {
  const MotionProfile p = testing::profile("small");
  const GaitSchedule g(p, 1.0, 20.0, 5);
  // Diagonal pairs move together.
  EXPECT_EQ(touchdowns(g, kLF), touchdowns(g, kRH));
  EXPECT_EQ(touchdowns(g, kRF), touchdowns(g, kLH));
  const auto& td = g.pairTouchdownsS();
  ASSERT_GT(td.size(), 60u);
  for (std::size_t i = 1; i < td.size(); ++i) ASSERT_NEAR(td[i] - td[i - 1], 0.275, 1.5e-9);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto& st = g.stances(leg);
    for (std::size_t i = 1; i + 1 < st.size(); ++i) {
      ASSERT_NEAR(st[i].liftoff_s - st[i].touchdown_s, 0.30, 1.5e-9);
      ASSERT_NEAR(st[i].touchdown_s - st[i - 1].liftoff_s, 0.25, 1.5e-9);
    }
  }
}

TEST(MotionGait, TrotAlwaysHasADiagonalPairOnTheGround) {
  for (const char* name : {"small", "large"}) {
    const GaitSchedule g(testing::profile(name), 1.0, 30.0, 11);
    int all_four = 0, samples = 0;
    for (TimeNs t = 0; t < 30 * kNsPerSecond; t += 1'000'000, ++samples) {
      int down = 0;
      for (int leg = 0; leg < kNumLegs; ++leg) {
        down += g.stances(leg)[g.stanceIndexAt(leg, t)].contains(t) ? 1 : 0;
      }
      ASSERT_TRUE(down == 2 || down == 4) << name << " t=" << t;
      all_four += down == 4;
    }
    // Four feet down: the standing second plus 2 (stance - swing) per stride of double support.
    EXPECT_GT(all_four, samples / 30);
  }
}

TEST(MotionGait, LargeProfileStridesAre700msWithJitterFromTheSeed) {
  const MotionProfile p = testing::profile("large");
  const GaitSchedule g(p, 1.0, 60.0, 3);
  const auto td = touchdowns(g, kLF);
  ASSERT_GT(td.size(), 80u);
  double sum = 0, sum2 = 0;
  const auto n = static_cast<double>(td.size() - 1);
  for (std::size_t i = 1; i < td.size(); ++i) {
    const double d = nsToSeconds(td[i] - td[i - 1]);
    sum += d;
    sum2 += d * d;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // Strides vary 3 % (1 sigma): the mean of ~85 is within 0.70 +- 5 sd/sqrt(n) ~ +-0.012 s; the
  // touchdown interval combines two strides' swing changes, so its sd lies near 0.7*0.03*1.2.
  EXPECT_NEAR(mean, 0.70, 0.012);
  EXPECT_GT(sd, 0.008);
  EXPECT_LT(sd, 0.05);

  EXPECT_EQ(touchdowns(GaitSchedule(p, 1.0, 60.0, 3), kRF), touchdowns(g, kRF));
  EXPECT_NE(touchdowns(GaitSchedule(p, 1.0, 60.0, 4), kRF), touchdowns(g, kRF));
}

TEST(MotionGait, PhaseIsMonotoneC2AndHitsTheStrideStarts) {
  const GaitSchedule g(testing::profile("large"), 1.0, 30.0, 9);
  constexpr double kTwoPi = 6.283185307179586;
  constexpr double h = 1e-5;
  for (double t = 0.5; t < 30.0; t += 0.00731) {
    const Jet p = g.phase(t);
    ASSERT_GT(p.d, 0.0);
    // Central differences: truncation h^2/6 |phi'''| ~ 1e-10 * 1e3; tolerances leave 100x room.
    ASSERT_NEAR((g.phase(t + h).v - g.phase(t - h).v) / (2 * h), p.d, 1e-6);
    ASSERT_NEAR((g.phase(t + h).d - g.phase(t - h).d) / (2 * h), p.dd, 1e-4);
  }
  const GaitSchedule::StrideAt first = g.strideAt(1.0);
  EXPECT_EQ(first.index, 0);
  EXPECT_NEAR(g.phase(first.start_s).v, 0.0, 1e-12);
  const GaitSchedule::StrideAt tenth = g.strideAt(first.start_s + 10 * 0.7 + 0.01);
  EXPECT_NEAR(g.phase(tenth.start_s).v, kTwoPi * tenth.index, 1e-9);
}

}  // namespace
}  // namespace walkvio::sim
