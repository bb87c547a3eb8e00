#include <ceres/loss_function.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "random_states.hpp"
#include "walkvio/core/math.hpp"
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
}

// A solver step may take a far point's inverse depth through 0: the residual must exist there and
// be continuous, and at lambda = 0 it is the anchor ray's, at infinity, where only the rotations
// count. A ray that leaves the observing camera backwards has none.
TEST(Reprojection, ResidualIsContinuousThroughInfiniteDepthAndUndefinedBehindTheCamera) {
  testing::RandomStates rs(4);
  const StereoScene s = makeScene(rs, false, false, 0.01);
  Eigen::Vector2d r_minus, r_zero, r_plus;
  ASSERT_TRUE(
      reprojectionResidual(s.obs, s.T_w_bi, s.T_w_bj, s.T_b_c0, s.T_b_c1, -1e-8, s.td, &r_minus));
  ASSERT_TRUE(
      reprojectionResidual(s.obs, s.T_w_bi, s.T_w_bj, s.T_b_c0, s.T_b_c1, 0.0, s.td, &r_zero));
  ASSERT_TRUE(
      reprojectionResidual(s.obs, s.T_w_bi, s.T_w_bj, s.T_b_c0, s.T_b_c1, 1e-8, s.td, &r_plus));
  EXPECT_LT((r_minus - r_zero).norm(), 1e-6);
  EXPECT_LT((r_plus - r_zero).norm(), 1e-6);

  const Eigen::Matrix3d R_o_a =
      (s.T_w_bj * s.T_b_c1).rotation().transpose() * (s.T_w_bi * s.T_b_c0).rotation();
  Eigen::Vector3d x_i = s.obs.x_i;
  x_i.head<2>() -= (s.td - s.obs.td_i_s) * s.obs.velocity_i;
  const Eigen::Vector3d ray_o = R_o_a * x_i;
  Eigen::Vector2d x_j = s.obs.x_j.head<2>();
  x_j -= (s.td - s.obs.td_j_s) * s.obs.velocity_j;
  const Eigen::Vector2d expected = s.obs.sqrt_information * (ray_o.head<2>() / ray_o.z() - x_j);
  EXPECT_LT((r_zero - expected).norm(), 1e-12);

  // The observing camera turned by pi about its x axis looks the other way.
  const Se3 turned =
      s.T_b_c1 * Se3(Eigen::Quaterniond(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX())),
                     Eigen::Vector3d::Zero());
  Eigen::Vector2d r;
  EXPECT_FALSE(
      reprojectionResidual(s.obs, s.T_w_bi, s.T_w_bj, s.T_b_c0, turned, s.lambda, s.td, &r));
  EXPECT_FALSE(reprojectionResidual(s.obs, s.T_w_bi, s.T_w_bj, s.T_b_c0, turned, 0.0, s.td, &r));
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

/// The stereo block's scene: left and right observations of one point in frame j.
struct StereoPairScene {
  StereoScene left;
  FeatureObservationPair right;
  double pi[7], pj[7], c0[7], c1[7], lambda[1], td[1];
};

StereoPairScene makeStereoPairScene(testing::RandomStates& rs, double noise) {
  StereoPairScene s;
  s.left = makeScene(rs, true, false, noise);
  // The right observation of the same point from frame j's camera 1.
  s.right = s.left.obs;
  const Eigen::Vector3d P_w = s.left.T_w_bi * (s.left.T_b_c0 * (s.left.obs.x_i / s.left.lambda));
  const Eigen::Vector3d P_o = (s.left.T_w_bj * s.left.T_b_c1).inverse() * P_w;
  s.right.x_j = P_o / P_o.z();
  s.right.x_j.head<2>() += rs.vector(noise).head<2>();
  s.right.velocity_j = rs.vector(0.5).head<2>();
  poseToParameters(s.left.T_w_bi, s.pi);
  poseToParameters(s.left.T_w_bj, s.pj);
  poseToParameters(s.left.T_b_c0, s.c0);
  poseToParameters(s.left.T_b_c1, s.c1);
  s.lambda[0] = s.left.lambda;
  s.td[0] = s.left.td;
  return s;
}

TEST(Reprojection, StereoBlockPassesTheJacobianCheckInsideAndOutsideTheHuberKernel) {
  testing::RandomStates rs(21);
  const PoseManifold m;
  int outliers = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // Residuals of about 0.01 (noise) against delta 0.02 and 0.002: both regions of the kernel,
    // and delta 0 (no kernel).
    StereoPairScene s = makeStereoPairScene(rs, 0.01);
    const double delta = trial % 3 == 0 ? 0.02 : (trial % 3 == 1 ? 0.002 : 0.0);
    const ReprojectionTwoFrameStereoFactor f(s.left.obs, s.right, delta);
    JacobianCheckOptions options;
    options.relative_tolerance = 1e-5;
    const auto check = checkJacobians(f, {s.pi, s.pj, s.c0, s.c1, s.lambda, s.td},
                                      {&m, &m, &m, &m, nullptr, nullptr}, options);
    EXPECT_TRUE(check.ok) << "stereo block, delta " << delta << ": " << check.failures.front();
    Eigen::Vector2d r;
    ASSERT_TRUE(reprojectionResidual(s.left.obs, s.left.T_w_bi, s.left.T_w_bj, s.left.T_b_c0,
                                     s.left.T_b_c0, s.lambda[0], s.td[0], &r));
    if (delta > 0.0 && r.norm() > delta) ++outliers;
  }
  EXPECT_GT(outliers, 5);  // the kernel's outer branch was exercised
}

TEST(Reprojection, StereoBlockCostEqualsThePairOfBlocksUnderCeresHuber) {
  testing::RandomStates rs(22);
  for (int trial = 0; trial < 20; ++trial) {
    StereoPairScene s = makeStereoPairScene(rs, 0.01);
    const double delta = 0.005;
    const ceres::HuberLoss huber(delta);
    const double* stereo_params[] = {s.pi, s.pj, s.c0, s.c1, s.lambda, s.td};
    const double* mono_params[] = {s.pi, s.pj, s.c0, s.lambda, s.td};
    double r4[4], r_left[2], r_right[2];
    ASSERT_TRUE(ReprojectionTwoFrameStereoFactor(s.left.obs, s.right, delta)
                    .Evaluate(stereo_params, r4, nullptr));
    ASSERT_TRUE(
        ReprojectionTwoFrameOneCamFactor(s.left.obs).Evaluate(mono_params, r_left, nullptr));
    ASSERT_TRUE(
        ReprojectionTwoFrameTwoCamFactor(s.right).Evaluate(stereo_params, r_right, nullptr));
    double rho_left[3], rho_right[3];
    huber.Evaluate(r_left[0] * r_left[0] + r_left[1] * r_left[1], rho_left);
    huber.Evaluate(r_right[0] * r_right[0] + r_right[1] * r_right[1], rho_right);
    const double stereo_cost = r4[0] * r4[0] + r4[1] * r4[1] + r4[2] * r4[2] + r4[3] * r4[3];
    EXPECT_NEAR(stereo_cost, rho_left[0] + rho_right[0], 1e-12 * (1.0 + stereo_cost));
    // Direction of each camera's residual is kept.
    EXPECT_NEAR(r4[0] * r_left[1] - r4[1] * r_left[0], 0.0, 1e-15);
    EXPECT_NEAR(r4[2] * r_right[1] - r4[3] * r_right[0], 0.0, 1e-15);
  }
}

}  // namespace
}  // namespace walkvio::estimator
