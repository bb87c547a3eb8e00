// Foot Jacobian against central differences, and the foot covariance formula.

#include <gtest/gtest.h>

#include <random>

#include "legs/robot_configs.hpp"
#include "support/fixtures.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/legs/leg_kinematics.hpp"

namespace walkvio::legs {
namespace {

using testing::anymalConfig;
using testing::modelsDir;

// Central differences with h = 1e-6 rad: truncation ~h^2 |s'''| ~ 1e-12 m, rounding
// ~eps |s| / h ~ 1e-10 m, against |J| ~ 0.5 m/rad: well inside 1e-7 relative.
constexpr double kStep = 1e-6;
constexpr double kRelative = 1e-7;

Eigen::Matrix3d numericJacobian(const LegKinematics& lk, int leg, const Eigen::VectorXd& q) {
  Eigen::Matrix3d J;
  const auto idx = lk.legJointIndices(leg);
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd qp = q;
    Eigen::VectorXd qm = q;
    qp(idx[static_cast<std::size_t>(k)]) += kStep;
    qm(idx[static_cast<std::size_t>(k)]) -= kStep;
    J.col(k) = (lk.footPositionBody(leg, qp) - lk.footPositionBody(leg, qm)) / (2.0 * kStep);
  }
  return J;
}

void expectJacobianMatches(const RobotConfig& config, unsigned seed) {
  const LegKinematics lk(config);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = testing::randomJoints(rng, lk.numJoints(), -2.5, 2.5);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Eigen::Matrix3d J = lk.footJacobianBody(leg, q);
      const Eigen::Matrix3d J_num = numericJacobian(lk, leg, q);
      EXPECT_LT((J - J_num).norm(), kRelative * J.norm()) << "leg " << leg << "\n"
                                                          << J << "\n"
                                                          << J_num;
    }
  }
}

Se3 someBodyFrame() {
  return Se3(Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 2, 0.5).normalized())),
             Eigen::Vector3d(0.3, 0.02, -0.1));
}

TEST(FootJacobian, MatchesCentralDifferencesAnymalC) {
  RobotConfig config =
      anymalConfig((modelsDir() / "anymal_c.urdf").string(), Eigen::Vector3d(0, 0, 0.0225));
  config.T_body_base = someBodyFrame();
  expectJacobianMatches(config, 21);
}

TEST(FootJacobian, MatchesCentralDifferencesAnymalCReference) {
  // The reference file chains many fixed and rotated frames: exercises the chain compilation.
  const auto reference = testing::sharedDir() / "robots" / "anymal_c.urdf";
  WALKVIO_REQUIRE_FIXTURE(reference);
  RobotConfig config = anymalConfig(reference.string(), Eigen::Vector3d(0.01, -0.02, 0.0225));
  config.T_body_base = someBodyFrame();
  expectJacobianMatches(config, 22);
}

TEST(FootJacobian, MatchesCentralDifferencesGo2) {
  const auto urdf = testing::sharedDir() / "robots" / "go2.urdf";
  WALKVIO_REQUIRE_FIXTURE(urdf);
  RobotConfig config = testing::unitreeConfig(urdf.string());
  config.foot_point_in_foot_link = Eigen::Vector3d(-0.002, 0, 0);
  config.T_body_base = someBodyFrame();
  expectJacobianMatches(config, 23);
}

TEST(FootJacobian, ColumnsFollowLegJointOrder) {
  // Listing a leg's joints in another order permutes the Jacobian columns the same way.
  RobotConfig config = anymalConfig((modelsDir() / "anymal_c.urdf").string());
  RobotConfig permuted = config;
  permuted.legs[0].joints = {"LF_KFE", "LF_HAA", "LF_HFE"};
  const LegKinematics a(config);
  const LegKinematics b(permuted);
  std::mt19937 rng(5);
  const Eigen::VectorXd q = testing::randomJoints(rng, 12, -1.0, 1.0);
  const Eigen::Matrix3d Ja = a.footJacobianBody(0, q);
  const Eigen::Matrix3d Jb = b.footJacobianBody(0, q);
  EXPECT_LT((Jb.col(0) - Ja.col(2)).norm(), 1e-15);
  EXPECT_LT((Jb.col(1) - Ja.col(0)).norm(), 1e-15);
  EXPECT_LT((Jb.col(2) - Ja.col(1)).norm(), 1e-15);
  EXPECT_EQ(b.legJointIndices(0), (std::array<int, 3>{2, 0, 1}));
}

TEST(FootCovariance, IsJacobianPropagationPlusFootNoise) {
  const LegKinematics lk(
      anymalConfig((modelsDir() / "anymal_c.urdf").string(), Eigen::Vector3d(0, 0, 0.0225)));
  std::mt19937 rng(9);
  const Eigen::VectorXd q = testing::randomJoints(rng, 12, -1.0, 1.0);
  const double sigma_theta = 0.002;
  const double sigma_foot = 0.01;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Matrix3d J = lk.footJacobianBody(leg, q);
    const Eigen::Matrix3d expected = sigma_theta * sigma_theta * J * J.transpose() +
                                     sigma_foot * sigma_foot * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d S = lk.footCovarianceBody(leg, q, sigma_theta, sigma_foot);
    EXPECT_LT((S - expected).norm(), 1e-18);
    EXPECT_LT((S - S.transpose()).norm(), 1e-20);
    // Zero encoder noise leaves only the isotropic foot term.
    EXPECT_LT((lk.footCovarianceBody(leg, q, 0.0, sigma_foot) -
               sigma_foot * sigma_foot * Eigen::Matrix3d::Identity())
                  .norm(),
              1e-20);
  }
  EXPECT_THROW(lk.footCovarianceBody(0, q, -1.0, 0.0), InvalidArgument);
}

TEST(FootCovariance, MatchesMonteCarloOfEncoderNoise) {
  // Independent check of the linearization: sample encoder noise, compare the sample covariance
  // of the foot point (50000 samples: sampling error ~1 % of the entries).
  const LegKinematics lk(anymalConfig((modelsDir() / "anymal_c.urdf").string()));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  const auto idx = lk.legJointIndices(0);
  q(idx[1]) = 0.6;
  q(idx[2]) = -1.2;
  const double sigma_theta = 0.01;
  std::mt19937 rng(17);
  std::normal_distribution<double> noise(0.0, sigma_theta);
  const Eigen::Vector3d mean = lk.footPositionBody(0, q);
  Eigen::Matrix3d sample = Eigen::Matrix3d::Zero();
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd qn = q;
    for (int k : idx) qn(k) += noise(rng);
    const Eigen::Vector3d d = lk.footPositionBody(0, qn) - mean;
    sample += d * d.transpose() / n;
  }
  const Eigen::Matrix3d S = lk.footCovarianceBody(0, q, sigma_theta, 0.0);
  EXPECT_LT((sample - S).norm(), 0.03 * S.norm());
}

}  // namespace
}  // namespace walkvio::legs
