#include <gtest/gtest.h>

#include "random_states.hpp"
#include "walkvio/estimator/factors/leg_factor.hpp"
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

}  // namespace
}  // namespace walkvio::estimator
