// Inverse kinematics: round trips at random reachable targets, joint limits, unreachable targets.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "legs/robot_configs.hpp"
#include "support/fixtures.hpp"
#include "walkvio/legs/leg_kinematics.hpp"

namespace walkvio::legs {
namespace {

using testing::anymalConfig;
using testing::legJoints;
using testing::modelsDir;

constexpr double kRoundTrip_m = 1e-10;

Se3 someBodyFrame() {
  return Se3(Eigen::Quaterniond(Eigen::AngleAxisd(-0.4, Eigen::Vector3d(0.3, 1, -2).normalized())),
             Eigen::Vector3d(-0.2, 0.1, 0.03));
}

/// Targets from random joint angles in [lo, hi] per joint; the seed is the truth plus noise.
void expectRoundTrips(const LegKinematics& lk, const std::array<std::pair<double, double>, 3>& box,
                      double seed_noise_rad, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, seed_noise_rad);
  int solved = 0;
  for (int trial = 0; trial < 100; ++trial) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      Eigen::Vector3d q_true;
      for (int k = 0; k < 3; ++k) {
        q_true(k) = std::uniform_real_distribution<double>(
            box[static_cast<std::size_t>(k)].first, box[static_cast<std::size_t>(k)].second)(rng);
      }
      const auto idx = lk.legJointIndices(leg);
      const Eigen::Vector3d target =
          lk.footPositionBody(leg, legJoints(lk.numJoints(), idx, q_true));
      const Eigen::Vector3d seed_q = q_true + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      const std::optional<Eigen::Vector3d> q = lk.inverseKinematics(leg, target, seed_q);
      ASSERT_TRUE(q.has_value()) << "leg " << leg << " trial " << trial;
      const Eigen::Vector3d reached = lk.footPositionBody(leg, legJoints(lk.numJoints(), idx, *q));
      EXPECT_LT((reached - target).norm(), kRoundTrip_m);
      const auto limits = lk.jointLimits(leg);
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE((*q)(k), limits[static_cast<std::size_t>(k)].first);
        EXPECT_LE((*q)(k), limits[static_cast<std::size_t>(k)].second);
      }
      ++solved;
    }
  }
  EXPECT_EQ(solved, 400);
}

TEST(InverseKinematics, RoundTripsAnymalC) {
  RobotConfig config =
      anymalConfig((modelsDir() / "anymal_c.urdf").string(), Eigen::Vector3d(0, 0, 0.0225));
  config.T_body_base = someBodyFrame();
  const LegKinematics lk(config);
  // Knee-bent stance region (the sign of KFE picks the branch), within the HAA limits of all legs.
  expectRoundTrips(lk, {{{-0.45, 0.45}, {-0.8, 1.2}, {-2.2, -0.3}}}, 0.15, 31);
  // The other knee branch (ANYmal C's hind legs stand with KFE > 0).
  expectRoundTrips(lk, {{{-0.45, 0.45}, {-1.2, 0.8}, {0.3, 2.2}}}, 0.15, 33);
}

TEST(InverseKinematics, RoundTripsFromANominalStanceSeed) {
  // The simulator seeds from the last solution; from one fixed stance seed it must also work.
  const LegKinematics lk(anymalConfig((modelsDir() / "anymal_c.urdf").string()));
  std::mt19937 rng(4);
  for (int trial = 0; trial < 200; ++trial) {
    const int leg = trial % kNumLegs;
    const Eigen::Vector3d q_true(std::uniform_real_distribution<double>(-0.3, 0.3)(rng),
                                 std::uniform_real_distribution<double>(0.2, 0.9)(rng),
                                 std::uniform_real_distribution<double>(-1.6, -0.6)(rng));
    const auto idx = lk.legJointIndices(leg);
    const Eigen::Vector3d target = lk.footPositionBody(leg, legJoints(12, idx, q_true));
    const auto q = lk.inverseKinematics(leg, target, Eigen::Vector3d(0.0, 0.5, -1.0));
    ASSERT_TRUE(q.has_value()) << trial;
    EXPECT_LT((lk.footPositionBody(leg, legJoints(12, idx, *q)) - target).norm(), kRoundTrip_m);
    EXPECT_LT((*q - q_true).norm(), 1e-8);  // same knee branch: the unique solution
  }
}

TEST(InverseKinematics, RoundTripsGo2WithTightLimits) {
  const auto urdf = testing::sharedDir() / "robots" / "go2.urdf";
  WALKVIO_REQUIRE_FIXTURE(urdf);
  RobotConfig config = testing::unitreeConfig(urdf.string());
  config.foot_point_in_foot_link = Eigen::Vector3d(-0.002, 0, 0);
  config.T_body_base = someBodyFrame();
  const LegKinematics lk(config);
  EXPECT_DOUBLE_EQ(lk.jointLimits(0)[2].second, -0.83776);
  expectRoundTrips(lk, {{{-0.8, 0.8}, {-0.5, 2.0}, {-2.5, -1.0}}}, 0.1, 32);
}

TEST(InverseKinematics, UnreachableTargetGivesNullopt) {
  const LegKinematics lk(anymalConfig((modelsDir() / "anymal_c.urdf").string()));
  // 2 m below the hip: the leg is about 0.65 m long.
  EXPECT_FALSE(
      lk.inverseKinematics(0, Eigen::Vector3d(0.3, 0.2, -2.0), Eigen::Vector3d(0, 0.5, -1.0))
          .has_value());
  // Inside the hip: closer than the knee can fold.
  EXPECT_FALSE(
      lk.inverseKinematics(0, Eigen::Vector3d(0.36, 0.19, 0.0), Eigen::Vector3d(0, 0.5, -1.0))
          .has_value());
}

TEST(InverseKinematics, TargetNeedingHaaBeyondItsLimitGivesNullopt) {
  // LF HAA is limited to [-0.72, 0.49] rad: a foot swung far outward (HAA = -1.2) is reachable
  // geometrically but not within the limits.
  const LegKinematics lk(anymalConfig((modelsDir() / "anymal_c.urdf").string()));
  const auto idx = lk.legJointIndices(0);
  const Eigen::Vector3d target =
      lk.footPositionBody(0, legJoints(12, idx, Eigen::Vector3d(-1.2, 0.5, -1.0)));
  EXPECT_FALSE(lk.inverseKinematics(0, target, Eigen::Vector3d(-0.6, 0.5, -1.0)).has_value());
}

TEST(InverseKinematics, TracksASmoothPathSeededFromThePreviousSolution) {
  // The simulator's use: 1 kHz solves along a foot path, each seeded from the previous step.
  const LegKinematics lk(anymalConfig((modelsDir() / "anymal_c.urdf").string()));
  const auto idx = lk.legJointIndices(0);
  Eigen::Vector3d seed(0.0, 0.5, -1.0);
  int solved = 0;
  for (int i = 0; i < 40000; ++i) {
    const double t = 1e-3 * i;
    const Eigen::Vector3d q_path(0.1 * std::sin(t), 0.5 + 0.2 * std::sin(2 * t),
                                 -1.0 + 0.3 * std::cos(t));
    const Eigen::Vector3d target = lk.footPositionBody(0, legJoints(12, idx, q_path));
    const auto q = lk.inverseKinematics(0, target, seed);
    if (q) {
      seed = *q;
      ++solved;
    }
  }
  EXPECT_EQ(solved, 40000);
}

}  // namespace
}  // namespace walkvio::legs
