#include <gtest/gtest.h>

#include "random_states.hpp"
#include "walkvio/estimator/factors/reprojection_factor.hpp"
#include "walkvio/estimator/jacobian_check.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"

namespace walkvio::estimator {
namespace {

struct StereoScene {
  Se3 T_w_bi, T_w_bj, T_b_c0, T_b_c1;
  double lambda = 0.25, td = 0.003;
  FeatureObservationPair obs;
};

/// A camera pair 5 cm apart looking forward from two nearby body poses, a point 4 m ahead, and
/// observations consistent with (anchor camera of i, observing camera of j) up to `noise`.
StereoScene makeScene(testing::RandomStates& rs, bool same_camera, bool same_frame, double noise) {
  StereoScene s;
  const Eigen::Matrix3d R_b_c = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
  s.T_b_c0 = Se3(Eigen::Quaterniond(R_b_c) * rs.rotation(0.05), Eigen::Vector3d(0.3, 0.02, 0.1));
  s.T_b_c1 = s.T_b_c0 * Se3(rs.rotation(0.02), Eigen::Vector3d(0.05, 0.0, 0.0) + rs.vector(0.005));
  s.T_w_bi = rs.pose(3.0);
  s.T_w_bj = same_frame ? s.T_w_bi : s.T_w_bi * Se3(rs.rotation(0.1), rs.vector(0.3));
  const Se3& T_b_co = same_camera ? s.T_b_c0 : s.T_b_c1;
  s.obs.x_i = Eigen::Vector3d(rs.uniform(-0.4, 0.4), rs.uniform(-0.3, 0.3), 1.0);
  s.lambda = rs.uniform(0.1, 0.5);
  const Eigen::Vector3d P_w = s.T_w_bi * (s.T_b_c0 * (s.obs.x_i / s.lambda));
  const Eigen::Vector3d P_o = (s.T_w_bj * T_b_co).inverse() * P_w;
  s.obs.x_j = P_o / P_o.z();
  s.obs.x_j.head<2>() += rs.vector(noise).head<2>();
  s.obs.velocity_i = rs.vector(0.5).head<2>();
  s.obs.velocity_j = rs.vector(0.5).head<2>();
  s.obs.td_i_s = 0.001;
  s.obs.td_j_s = 0.002;
  // Identity weighting: the check then resolves the kernel's entries to 1e-8 absolute; the
  // weighting is a constant linear map applied after it (tested in WeightingScalesTheResidual).
  s.obs.sqrt_information = Eigen::Matrix2d::Identity();
  return s;
}

TEST(Reprojection, ResidualVanishesForConsistentObservations) {
  testing::RandomStates rs(3);
  StereoScene s = makeScene(rs, false, false, 0.0);
  s.obs.velocity_i.setZero();
  s.obs.velocity_j.setZero();
  Eigen::Vector2d r;
  ASSERT_TRUE(
      reprojectionResidual(s.obs, s.T_w_bi, s.T_w_bj, s.T_b_c0, s.T_b_c1, s.lambda, s.td, &r));
  EXPECT_LT(r.norm(), 1e-9);
  EXPECT_FALSE(reprojectionResidual(s.obs, s.T_w_bi, s.T_w_bj, s.T_b_c0, s.T_b_c1, -0.2, s.td, &r));
}

TEST(Reprojection, WeightingScalesTheResidualAndJacobians) {
  testing::RandomStates rs(4);
  StereoScene s = makeScene(rs, false, false, 0.01);
  Eigen::Vector2d r1, r2;
  ReprojectionJacobians J1, J2;
  ASSERT_TRUE(reprojectionResidual(s.obs, s.T_w_bi, s.T_w_bj, s.T_b_c0, s.T_b_c1, s.lambda, s.td,
                                   &r1, &J1));
  s.obs.sqrt_information = 385.0 / 1.5 * Eigen::Matrix2d::Identity();
  ASSERT_TRUE(reprojectionResidual(s.obs, s.T_w_bi, s.T_w_bj, s.T_b_c0, s.T_b_c1, s.lambda, s.td,
                                   &r2, &J2));
  EXPECT_LT((r2 - 385.0 / 1.5 * r1).norm(), 1e-9);
  EXPECT_LT((J2.pose_i - 385.0 / 1.5 * J1.pose_i).norm(), 1e-9);
  EXPECT_LT((J2.td - 385.0 / 1.5 * J1.td).norm(), 1e-9);
}

TEST(Reprojection, AllThreeFactorsPassTheJacobianCheck) {
  testing::RandomStates rs(9);
  const PoseManifold m;
  for (int trial = 0; trial < 30; ++trial) {
    {
      StereoScene s = makeScene(rs, true, false, 0.01);
      double pi[7], pj[7], c[7], lambda[1] = {s.lambda}, td[1] = {s.td};
      poseToParameters(s.T_w_bi, pi);
      poseToParameters(s.T_w_bj, pj);
      poseToParameters(s.T_b_c0, c);
      const ReprojectionTwoFrameOneCamFactor f(s.obs);
      const auto check = checkJacobians(f, {pi, pj, c, lambda, td}, {&m, &m, &m, nullptr, nullptr});
      EXPECT_TRUE(check.ok) << "two frames one cam: " << check.failures.front();
    }
    {
      StereoScene s = makeScene(rs, false, false, 0.01);
      double pi[7], pj[7], c0[7], c1[7], lambda[1] = {s.lambda}, td[1] = {s.td};
      poseToParameters(s.T_w_bi, pi);
      poseToParameters(s.T_w_bj, pj);
      poseToParameters(s.T_b_c0, c0);
      poseToParameters(s.T_b_c1, c1);
      const ReprojectionTwoFrameTwoCamFactor f(s.obs);
      const auto check =
          checkJacobians(f, {pi, pj, c0, c1, lambda, td}, {&m, &m, &m, &m, nullptr, nullptr});
      EXPECT_TRUE(check.ok) << "two frames two cams: " << check.failures.front();
    }
    {
      StereoScene s = makeScene(rs, false, true, 0.01);
      double c0[7], c1[7], lambda[1] = {s.lambda}, td[1] = {s.td};
      poseToParameters(s.T_b_c0, c0);
      poseToParameters(s.T_b_c1, c1);
      const ReprojectionOneFrameTwoCamFactor f(s.obs);
      const auto check = checkJacobians(f, {c0, c1, lambda, td}, {&m, &m, nullptr, nullptr});
      EXPECT_TRUE(check.ok) << "one frame two cams: " << check.failures.front();
    }
  }
}

TEST(Reprojection, ConstantBlocksLeaveTheOtherJacobiansUnchanged) {
  // In the window the extrinsics and td are constant (Ceres passes null for their Jacobians),
  // and the factor skips them: the pose and inverse-depth Jacobians must not change.
  testing::RandomStates rs(11);
  const StereoScene s = makeScene(rs, false, false, 0.01);
  double pi[7], pj[7], c0[7], c1[7], lambda[1] = {s.lambda}, td[1] = {s.td};
  poseToParameters(s.T_w_bi, pi);
  poseToParameters(s.T_w_bj, pj);
  poseToParameters(s.T_b_c0, c0);
  poseToParameters(s.T_b_c1, c1);
  const double* params[] = {pi, pj, c0, c1, lambda, td};
  const ReprojectionTwoFrameTwoCamFactor f(s.obs);
  double r_all[2], r_some[2];
  double J_all[6][14], J_some[6][14];
  double* all[] = {J_all[0], J_all[1], J_all[2], J_all[3], J_all[4], J_all[5]};
  double* some[] = {J_some[0], J_some[1], nullptr, nullptr, J_some[4], nullptr};
  ASSERT_TRUE(f.Evaluate(params, r_all, all));
  ASSERT_TRUE(f.Evaluate(params, r_some, some));
  EXPECT_EQ(r_all[0], r_some[0]);
  EXPECT_EQ(r_all[1], r_some[1]);
  for (const int b : {0, 1, 4}) {
    const int size = b < 4 ? 14 : 2;
    for (int i = 0; i < size; ++i) EXPECT_EQ(J_all[b][i], J_some[b][i]) << "block " << b;
  }
}

}  // namespace
}  // namespace walkvio::estimator
