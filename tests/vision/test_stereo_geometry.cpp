#include <gtest/gtest.h>

#include <random>

#include "walkvio/core/so3.hpp"
#include "walkvio/vision/stereo_geometry.hpp"

namespace walkvio::vision {
namespace {

TEST(StereoGeometry, TrueMatchesHaveZeroEpipolarErrorAndOffsetsShowInPixels) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> lateral(-2.0, 2.0), depth(1.0, 10.0);
  const Se3 T_cam0_cam1(so3::exp(Eigen::Vector3d(0.01, -0.02, 0.005)),
                        Eigen::Vector3d(0.11, 0.002, -0.001));
  const Se3 T_cam1_cam0 = T_cam0_cam1.inverse();
  const Eigen::Matrix3d E = essentialMatrix(T_cam1_cam0);
  const double fx = 458.0, fy = 457.0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p0(lateral(rng), lateral(rng), depth(rng));
    const Eigen::Vector3d p1 = T_cam1_cam0 * p0;
    const Eigen::Vector2d xy0 = p0.head<2>() / p0.z();
    const Eigen::Vector2d xy1 = p1.head<2>() / p1.z();
    EXPECT_LT(epipolarErrorPx(E, xy0, xy1, fx, fy), 1e-9);
  }
  // Rectified rig: the epipolar lines are horizontal, so a vertical offset of d px is d px.
  const Eigen::Matrix3d E_rectified =
      essentialMatrix(Se3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.05, 0.0, 0.0)));
  const Eigen::Vector2d xy0(0.1, 0.2);
  const Eigen::Vector2d xy1(0.08, 0.2 + 1.5 / fy);
  EXPECT_NEAR(epipolarErrorPx(E_rectified, xy0, xy1, fx, fy), 1.5, 1e-9);
}

TEST(StereoGeometry, StereoExtrinsicsComposeBodyTransforms) {
  const Se3 T_body_cam0(so3::exp(Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(1, 2, 3));
  const Se3 T_cam0_cam1(so3::exp(Eigen::Vector3d(-0.01, 0.0, 0.02)), Eigen::Vector3d(0.1, 0, 0));
  const Se3 T_body_cam1 = T_body_cam0 * T_cam0_cam1;
  const Se3 T = stereoExtrinsics(T_body_cam0, T_body_cam1);
  EXPECT_LT((T.matrix() - T_cam0_cam1.matrix()).norm(), 1e-12);
}

TEST(StereoGeometry, RotatedDisparityIsBaselineOverDepth) {
  const double fx = 400.0, fy = 410.0, baseline = 0.05, depth = 2.5;
  const Eigen::Matrix3d R_cam0_cam1 = so3::exp(Eigen::Vector3d(0.0, 0.03, 0.0));
  const Se3 T_cam0_cam1(R_cam0_cam1, Eigen::Vector3d(baseline, 0.0, 0.0));
  const Eigen::Vector3d p0(0.3, -0.2, depth);
  const Eigen::Vector3d p1 = T_cam0_cam1.inverse() * p0;
  const auto d =
      rotatedDisparityPx(p0.head<2>() / p0.z(), p1.head<2>() / p1.z(), R_cam0_cam1, fx, fy);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->x(), fx * baseline / depth, 1e-9);
  EXPECT_NEAR(d->y(), 0.0, 1e-9);
}

}  // namespace
}  // namespace walkvio::vision
