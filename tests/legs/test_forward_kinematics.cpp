// Forward kinematics of the project's models against the reference descriptions and the
// published values (../shared/robots/README.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "legs/robot_configs.hpp"
#include "support/fixtures.hpp"
#include "walkvio/legs/leg_kinematics.hpp"

namespace walkvio::legs {
namespace {

using testing::anymalConfig;
using testing::legJoints;
using testing::modelsDir;
using testing::sharedDir;
using testing::unitreeConfig;

// Our model and the reference encode the same kinematics through different frame layouts, so
// they agree to rounding (about 1e-15 m); 1e-9 m leaves room for the truncated pi/2 of the
// reference's imu rotation.
constexpr double kModelAgreement = 1e-9;
// Published values are rounded to 5 decimals: each coordinate is within 5e-6 m.
constexpr double kPublished = 5e-6 + 1e-12;

double maxAbs(const Eigen::Vector3d& v) { return v.cwiseAbs().maxCoeff(); }

void expectModelsAgree(const std::string& ours, const std::string& reference,
                       const Eigen::Vector3d& foot_point) {
  const LegKinematics a(anymalConfig(ours, foot_point));
  const LegKinematics b(anymalConfig(reference, foot_point));
  std::mt19937 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = testing::randomJoints(rng, 12, -3.2, 3.2);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_LT((a.footPositionBody(leg, q) - b.footPositionBody(leg, q)).norm(), kModelAgreement)
          << "leg " << legNames()[static_cast<std::size_t>(leg)] << " trial " << trial;
      // The whole foot frame agrees, not only its origin.
      const std::string foot = legNames()[static_cast<std::size_t>(leg)] + "_FOOT";
      const Se3 Ta = a.linkPoseInBase(foot, q);
      const Se3 Tb = b.linkPoseInBase(foot, q);
      EXPECT_LT((Ta.matrix() - Tb.matrix()).norm(), kModelAgreement) << foot;
    }
  }
}

TEST(ForwardKinematics, AnymalCModelMatchesReferenceAtRandomAngles) {
  const auto reference = sharedDir() / "robots" / "anymal_c.urdf";
  WALKVIO_REQUIRE_FIXTURE(reference);
  expectModelsAgree((modelsDir() / "anymal_c.urdf").string(), reference.string(),
                    Eigen::Vector3d::Zero());
  expectModelsAgree((modelsDir() / "anymal_c.urdf").string(), reference.string(),
                    Eigen::Vector3d(0, 0, 0.0225));
}

TEST(ForwardKinematics, AnymalBModelMatchesReferenceAtRandomAngles) {
  const auto reference = sharedDir() / "robots" / "anymal_b.urdf";
  WALKVIO_REQUIRE_FIXTURE(reference);
  expectModelsAgree((modelsDir() / "anymal_b.urdf").string(), reference.string(),
                    Eigen::Vector3d(0, 0, 0.02325));
}

TEST(ForwardKinematics, AnymalCImuLinkMatchesReference) {
  const auto reference = sharedDir() / "robots" / "anymal_c.urdf";
  WALKVIO_REQUIRE_FIXTURE(reference);
  const LegKinematics ours(anymalConfig((modelsDir() / "anymal_c.urdf").string()));
  const LegKinematics ref(anymalConfig(reference.string()));
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  EXPECT_LT(
      (ours.linkPoseInBase("imu_link", q).matrix() - ref.linkPoseInBase("imu_link", q).matrix())
          .norm(),
      kModelAgreement);
}

TEST(ForwardKinematics, AnymalCPublishedFootPositions) {
  const LegKinematics lk(anymalConfig((modelsDir() / "anymal_c.urdf").string()));
  const auto lf = lk.legJointIndices(0);
  EXPECT_LT(maxAbs(lk.footPositionBody(0, Eigen::VectorXd::Zero(12)) -
                   Eigen::Vector3d(0.44775, 0.30116, -0.62297)),
            kPublished);
  EXPECT_LT(maxAbs(lk.footPositionBody(0, legJoints(12, lf, Eigen::Vector3d(0, 0.4, -0.8))) -
                   Eigen::Vector3d(0.46143, 0.30116, -0.53954)),
            kPublished);
  // The other legs mirror LF at q = 0.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(12);
  EXPECT_LT(maxAbs(lk.footPositionBody(1, zero) - Eigen::Vector3d(0.44775, -0.30116, -0.62297)),
            kPublished);
  EXPECT_LT(maxAbs(lk.footPositionBody(2, zero) - Eigen::Vector3d(-0.44775, 0.30116, -0.62297)),
            kPublished);
  EXPECT_LT(maxAbs(lk.footPositionBody(3, zero) - Eigen::Vector3d(-0.44775, -0.30116, -0.62297)),
            kPublished);
}

TEST(ForwardKinematics, AnymalCFootPointAndBodyFrameAreApplied) {
  // s = T_body_base * T_base_foot * foot_point: check with a non-trivial T_body_base.
  RobotConfig config =
      anymalConfig((modelsDir() / "anymal_c.urdf").string(), Eigen::Vector3d(0, 0, 0.0225));
  config.T_body_base =
      Se3(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized())),
          Eigen::Vector3d(0.1, -0.2, 0.05));
  const LegKinematics lk(config);
  std::mt19937 rng(3);
  const Eigen::VectorXd q = testing::randomJoints(rng, 12, -1.0, 1.0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Se3 T_base_foot =
        lk.linkPoseInBase(legNames()[static_cast<std::size_t>(leg)] + "_FOOT", q);
    const Eigen::Vector3d expected =
        config.T_body_base * (T_base_foot * Eigen::Vector3d(0, 0, 0.0225));
    EXPECT_LT((lk.footPositionBody(leg, q) - expected).norm(), 1e-14);
  }
}

TEST(ForwardKinematics, Go2PublishedFootPositions) {
  const auto urdf = sharedDir() / "robots" / "go2.urdf";
  WALKVIO_REQUIRE_FIXTURE(urdf);
  const LegKinematics lk(unitreeConfig(urdf.string()));
  const auto fl = lk.legJointIndices(0);
  const Eigen::Vector3d bent(0, 0.9, -1.8);
  EXPECT_LT(maxAbs(lk.footPositionBody(0, legJoints(12, fl, bent)) -
                   Eigen::Vector3d(0.1934, 0.142, -0.26481)),
            kPublished);
  EXPECT_LT(maxAbs(lk.footPositionBody(0, Eigen::VectorXd::Zero(12)) -
                   Eigen::Vector3d(0.1934, 0.142, -0.426)),
            kPublished);
  // LH = RL mirrors FL in x.
  const auto rl = lk.legJointIndices(2);
  EXPECT_LT(maxAbs(lk.footPositionBody(2, legJoints(12, rl, bent)) -
                   Eigen::Vector3d(-0.1934, 0.142, -0.26481)),
            kPublished);
  EXPECT_LT((lk.linkPoseInBase("imu", Eigen::VectorXd::Zero(12)).translation() -
             Eigen::Vector3d(-0.02557, 0, 0.04232))
                .norm(),
            1e-12);
}

TEST(ForwardKinematics, Go1PublishedFootPositions) {
  const auto urdf = sharedDir() / "robots" / "go1.urdf";
  WALKVIO_REQUIRE_FIXTURE(urdf);
  const LegKinematics lk(unitreeConfig(urdf.string()));
  const auto fr = lk.legJointIndices(1);  // RF = FR
  EXPECT_LT(maxAbs(lk.footPositionBody(1, legJoints(12, fr, Eigen::Vector3d(0, 0.9, -1.8))) -
                   Eigen::Vector3d(0.1881, -0.12675, -0.26481)),
            kPublished);
  EXPECT_LT(maxAbs(lk.footPositionBody(1, legJoints(12, fr, Eigen::Vector3d(0.1, 0.7, -1.5))) -
                   Eigen::Vector3d(0.20368, -0.09527, -0.31774)),
            kPublished);
  // base -> trunk is an identity joint, so imu_link sits at its published place in base.
  EXPECT_LT((lk.linkPoseInBase("imu_link", Eigen::VectorXd::Zero(12)).translation() -
             Eigen::Vector3d(-0.01592, -0.06659, -0.00617))
                .norm(),
            1e-12);
}

TEST(ForwardKinematics, JointVectorOrderFollowsJointOrder) {
  // Reversing joint_order must move each leg's angles to the new indices, not change the FK.
  const RobotConfig config = anymalConfig((modelsDir() / "anymal_c.urdf").string());
  RobotConfig reversed = config;
  std::reverse(reversed.joint_order.begin(), reversed.joint_order.end());
  const LegKinematics a(config);
  const LegKinematics b(reversed);
  std::mt19937 rng(11);
  const Eigen::VectorXd q = testing::randomJoints(rng, 12, -1.0, 1.0);
  const Eigen::VectorXd q_reversed = q.reverse();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_EQ(b.legJointIndices(leg)[0], 11 - a.legJointIndices(leg)[0]);
    EXPECT_LT((a.footPositionBody(leg, q) - b.footPositionBody(leg, q_reversed)).norm(), 1e-15);
  }
}

TEST(ForwardKinematics, ReportsJointLimitsAndCounts) {
  const LegKinematics lk(anymalConfig((modelsDir() / "anymal_c.urdf").string()));
  EXPECT_EQ(lk.numJoints(), 12);
  EXPECT_EQ(lk.jointOrder().front(), "LF_HAA");
  const auto lf = lk.jointLimits(0);
  EXPECT_DOUBLE_EQ(lf[0].first, -0.72);
  EXPECT_DOUBLE_EQ(lf[0].second, 0.49);
  EXPECT_DOUBLE_EQ(lf[2].second, 9.42477796077);
  const auto rf = lk.jointLimits(1);
  EXPECT_DOUBLE_EQ(rf[0].first, -0.49);
  EXPECT_DOUBLE_EQ(rf[0].second, 0.72);
}

}  // namespace
}  // namespace walkvio::legs
