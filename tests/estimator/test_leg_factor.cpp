#include <gtest/gtest.h>

#include "random_states.hpp"
#include "walkvio/estimator/factors/leg_factor.hpp"
#include "walkvio/estimator/factors/robust_loss.hpp"
#include "walkvio/estimator/jacobian_check.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"

namespace walkvio::estimator {
namespace {

/// A foot fixed at p_foot_world seen from two body poses: s = T_world_body^-1 p_foot.
LegFootPair stationaryFoot(const Se3& T_i, const Se3& T_j, const Eigen::Vector3d& p_foot_world) {
  LegFootPair pair;
  pair.s_i_body = T_i.inverse() * p_foot_world;
  pair.s_j_body = T_j.inverse() * p_foot_world;
  return pair;
}

TEST(LegFactor, ResidualVanishesForAStationaryFoot) {
  testing::RandomStates rs(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Se3 T_i = rs.pose(2.0), T_j = rs.pose(2.0);
    const LegFootPair pair = stationaryFoot(T_i, T_j, rs.vector(3.0));
    EXPECT_LT(legResidual(pair, T_i, T_j).norm(), 1e-12);
  }
}

TEST(LegFactor, ResidualIsTheFootDisplacementInBodyJ) {
  // A foot that moved by d (world) between t_i and t_j: s_j sees the moved foot, r = R_j^T d.
  testing::RandomStates rs(4);
  const Se3 T_i = rs.pose(1.0), T_j = rs.pose(1.0);
  const Eigen::Vector3d p = rs.vector(1.0), d(0.03, -0.01, 0.02);
  LegFootPair pair;
  pair.s_i_body = T_i.inverse() * p;
  pair.s_j_body = T_j.inverse() * (p + d);
  const Eigen::Vector3d expected = T_j.rotation().transpose() * d;
  EXPECT_LT((legResidual(pair, T_i, T_j) - expected).norm(), 1e-12);
}

TEST(LegFactor, JacobiansEqualCentralDifferencesOnTheManifold) {
  testing::RandomStates rs(5);
  const PoseManifold m;
  for (int trial = 0; trial < 30; ++trial) {
    const Se3 T_i = rs.pose(1.0), T_j = rs.pose(1.0);
    LegFootPair pair = stationaryFoot(T_i, T_j, rs.vector(1.0));
    pair.s_j_body += rs.vector(0.05);  // away from the solution as well
    // A full weight (L Gamma with a rotation-like Gamma) exercises every entry.
    pair.weight = Eigen::Matrix3d::Identity() * 50.0 + 10.0 * Eigen::Matrix3d::Random();
    double pi[7], pj[7];
    poseToParameters(T_i, pi);
    poseToParameters(T_j, pj);
    const LegFactor f(pair);
    const auto check = checkJacobians(f, {pi, pj}, {&m, &m});
    EXPECT_TRUE(check.ok) << (check.failures.empty() ? "" : check.failures.front());
  }
}

TEST(LegFactor, SquareRootInformationWhitensTheCovariance) {
  testing::RandomStates rs(6);
  const Eigen::Matrix3d A = Eigen::Matrix3d::Random();
  const Eigen::Matrix3d cov_i = 1e-4 * (A * A.transpose() + Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d cov_j = 2e-4 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d R_i = rs.rotation().toRotationMatrix(), R_j = rs.rotation().toRotationMatrix();
  const Eigen::Matrix3d sigma = legResidualCovariance(R_i, R_j, cov_i, cov_j, 1e-5);
  const Eigen::Matrix3d R_ji = R_j.transpose() * R_i;
  EXPECT_LT((sigma - (cov_j + R_ji * cov_i * R_ji.transpose() + 1e-5 * Eigen::Matrix3d::Identity()))
                .norm(),
            1e-15);
  Eigen::Matrix3d L;
  ASSERT_TRUE(squareRootInformation(sigma, &L));
  EXPECT_LT((L * sigma * L.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  EXPECT_FALSE(squareRootInformation(-sigma, &L));
  Eigen::Matrix3d nan_sigma = sigma;
  nan_sigma(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(squareRootInformation(nan_sigma, &L));
}

TEST(LegLoss, ScaledByTheWeightGainTheLossScalesTheCostExactly) {
  // rho_{a g}(g^2 s) = g^2 rho_a(s): inliers and outliers are told apart on the unweighted
  // whitened residual, whatever the weight (robust_loss.hpp).
  EXPECT_NEAR(weightGain(Eigen::Matrix3d::Identity()), 1.0, 1e-15);
  EXPECT_NEAR(weightGain(7.0 * Eigen::Matrix3d::Identity()), 7.0, 1e-14);
  const double a = 3.0;
  for (const RobustLoss kind : {RobustLoss::kHuber, RobustLoss::kCauchy}) {
    const auto unweighted = makeRobustLoss(kind, a);
    ASSERT_TRUE(unweighted);
    for (const double g : {0.5, 3.0, 20.0}) {
      const auto weighted = makeRobustLoss(kind, a * g);
      for (const double s : {0.1, 3.0, 9.0, 50.0, 1e4}) {
        double rho[3], rho_w[3];
        unweighted->Evaluate(s, rho);
        weighted->Evaluate(g * g * s, rho_w);
        EXPECT_NEAR(rho_w[0], g * g * rho[0], 1e-9 * g * g * rho[0]) << "g " << g << " s " << s;
        // The effective weight of the residual, rho'(g^2 s) g^2, is g^2 rho'(s): the loss does
        // not undo the weight.
        EXPECT_NEAR(rho_w[1], rho[1], 1e-12) << "g " << g << " s " << s;
      }
    }
  }
  // A weight of 10 against a fixed scale: an inlier (s = 3) would keep only 3 % of its weight.
  const auto fixed = makeRobustLoss(RobustLoss::kCauchy, a);
  double rho[3];
  fixed->Evaluate(100.0 * 3.0, rho);
  EXPECT_LT(rho[1], 0.03);
  EXPECT_FALSE(makeRobustLoss(RobustLoss::kNone, a));
}

}  // namespace
}  // namespace walkvio::estimator
