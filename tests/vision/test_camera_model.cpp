#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <vector>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/math.hpp"
#include "walkvio/vision/camera_model.hpp"

namespace walkvio::vision {
namespace {

// EuRoC V1_01 cam0 (sensor.yaml).
CameraIntrinsics eurocCam0() {
  CameraIntrinsics k;
  k.width = 752;
  k.height = 480;
  k.fx = 458.654;
  k.fy = 457.296;
  k.cx = 367.215;
  k.cy = 248.375;
  k.model = DistortionModel::kRadialTangential;
  k.distortion = {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05};
  return k;
}

// A wide fisheye (about 190 deg field of view), Kannala-Brandt coefficients of the size seen in
// T265 / VINS-Fusion fisheye calibrations.
CameraIntrinsics fisheye() {
  CameraIntrinsics k;
  k.width = 848;
  k.height = 800;
  k.fx = 286.18;
  k.fy = 286.39;
  k.cx = 416.94;
  k.cy = 403.75;
  k.model = DistortionModel::kEquidistant;
  k.distortion = {-0.0111, 0.0489, -0.0466, 0.0090};
  return k;
}

TEST(CameraModel, RadialTangentialPixelRoundTripBelow1e9Px) {
  const CameraModel camera(eurocCam0());
  double worst = 0.0;
  for (int v = 0; v < camera.height(); v += 6) {
    for (int u = 0; u < camera.width(); u += 6) {
      const Eigen::Vector2d uv(u + 0.25, v + 0.75);
      const auto xy = camera.pixelToNormalized(uv);
      ASSERT_TRUE(xy.has_value()) << "undistortion failed at " << uv.transpose();
      worst = std::max(worst, (camera.normalizedToPixel(*xy) - uv).norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(CameraModel, EquidistantPixelRoundTripBelow1e9PxAndBearingsBeyond90Deg) {
  const CameraModel camera(fisheye());
  double worst_normalized = 0.0;
  double worst_bearing = 0.0;
  int beyond_90 = 0;
  for (int v = 0; v < camera.height(); v += 8) {
    for (int u = 0; u < camera.width(); u += 8) {
      const Eigen::Vector2d uv(u + 0.5, v + 0.25);
      const auto bearing = camera.unproject(uv);
      ASSERT_TRUE(bearing.has_value()) << uv.transpose();
      EXPECT_NEAR(bearing->norm(), 1.0, 1e-12);
      const auto back = camera.project(*bearing);
      ASSERT_TRUE(back.has_value());
      worst_bearing = std::max(worst_bearing, (*back - uv).norm());
      if (bearing->z() <= 0.0) {
        ++beyond_90;
        continue;
      }
      const auto xy = camera.pixelToNormalized(uv);
      if (bearing->z() < 0.02) continue;  // within ~1 deg of 90 deg: x/z is huge and ill-posed
      ASSERT_TRUE(xy.has_value()) << uv.transpose();
      worst_normalized = std::max(worst_normalized, (camera.normalizedToPixel(*xy) - uv).norm());
    }
  }
  EXPECT_LT(worst_normalized, 1e-9);
  EXPECT_LT(worst_bearing, 1e-9);
  EXPECT_GT(beyond_90, 0) << "the test grid should reach rays beyond 90 deg";
}

TEST(CameraModel, NormalizedRoundTripBothModels) {
  for (const CameraIntrinsics& k : {eurocCam0(), fisheye()}) {
    const CameraModel camera(k);
    for (double x = -0.6; x <= 0.6; x += 0.05) {
      for (double y = -0.45; y <= 0.45; y += 0.05) {
        const Eigen::Vector2d xy(x, y);
        const auto back = camera.pixelToNormalized(camera.normalizedToPixel(xy));
        ASSERT_TRUE(back.has_value());
        // 1e-9 px in the image is about 2e-12 in normalised coordinates at fx ~ 460.
        EXPECT_LT((*back - xy).norm(), 1e-11) << toString(k.model) << " at " << xy.transpose();
      }
    }
  }
}

TEST(CameraModel, DistortionMatchesOpenCv) {
  const std::vector<cv::Point3d> points{
      {0.1, -0.2, 1.0}, {-0.5, 0.3, 1.2}, {0.02, 0.01, 2.0}, {0.9, 0.7, 1.0}, {-0.3, -0.45, 0.8}};
  const cv::Vec3d no_rotation(0, 0, 0), no_translation(0, 0, 0);
  {
    const CameraIntrinsics k = eurocCam0();
    const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
    const cv::Vec4d d(k.distortion[0], k.distortion[1], k.distortion[2], k.distortion[3]);
    std::vector<cv::Point2d> expected;
    cv::projectPoints(points, no_rotation, no_translation, K, d, expected);
    const CameraModel camera(k);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto uv = camera.project({points[i].x, points[i].y, points[i].z});
      ASSERT_TRUE(uv.has_value());
      EXPECT_NEAR(uv->x(), expected[i].x, 1e-9);
      EXPECT_NEAR(uv->y(), expected[i].y, 1e-9);
    }
  }
  {
    const CameraIntrinsics k = fisheye();
    const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
    const cv::Vec4d d(k.distortion[0], k.distortion[1], k.distortion[2], k.distortion[3]);
    std::vector<cv::Point2d> expected;
    cv::fisheye::projectPoints(points, expected, no_rotation, no_translation, K, d);
    const CameraModel camera(k);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto uv = camera.project({points[i].x, points[i].y, points[i].z});
      ASSERT_TRUE(uv.has_value());
      EXPECT_NEAR(uv->x(), expected[i].x, 1e-9);
      EXPECT_NEAR(uv->y(), expected[i].y, 1e-9);
    }
  }
}

TEST(CameraModel, DistortionJacobianMatchesCentralDifferences) {
  CameraIntrinsics none = eurocCam0();
  none.model = DistortionModel::kNone;
  const std::vector<Eigen::Vector2d> samples{{0.3, -0.2},   {-0.55, 0.4}, {0.0, 0.0},
                                             {1e-8, -2e-8}, {0.01, 0.7},  {-0.8, -0.6}};
  for (const CameraIntrinsics& k : {eurocCam0(), fisheye(), none}) {
    const CameraModel camera(k);
    for (const Eigen::Vector2d& xy : samples) {
      Eigen::Matrix2d J;
      camera.distort(xy, &J);
      Eigen::Matrix2d J_numeric;
      constexpr double kStep = 1e-6;
      for (int c = 0; c < 2; ++c) {
        Eigen::Vector2d dx = Eigen::Vector2d::Zero();
        dx[c] = kStep;
        J_numeric.col(c) = (camera.distort(xy + dx) - camera.distort(xy - dx)) / (2.0 * kStep);
      }
      EXPECT_LT((J - J_numeric).lpNorm<Eigen::Infinity>(), 1e-8)
          << toString(k.model) << " at " << xy.transpose() << "\nJ\n"
          << J << "\nnumeric\n"
          << J_numeric;
    }
  }
}

TEST(CameraModel, ProjectRejectsPointsBehindTheCamera) {
  const CameraModel pinhole(eurocCam0());
  EXPECT_FALSE(pinhole.project({0.1, 0.2, -1.0}).has_value());
  EXPECT_FALSE(pinhole.project({0.1, 0.2, 0.0}).has_value());
  const CameraModel fish(fisheye());
  // 100 deg from the axis: still in front of the fisheye.
  const double a = 100.0 * kPi / 180.0;
  EXPECT_TRUE(fish.project({std::sin(a), 0.0, std::cos(a)}).has_value());
  EXPECT_FALSE(fish.project({0.0, 0.0, -1.0}).has_value());
}

TEST(CameraModel, PixelToNormalizedRefusesFisheyeRaysBeyond90Deg) {
  const CameraModel fish(fisheye());
  const double a = 100.0 * kPi / 180.0;
  const auto uv = fish.project({std::sin(a), 0.0, std::cos(a)});
  ASSERT_TRUE(uv.has_value());
  EXPECT_FALSE(fish.pixelToNormalized(*uv).has_value());
  EXPECT_TRUE(fish.unproject(*uv).has_value());
}

TEST(CameraModel, InvalidIntrinsicsThrow) {
  CameraIntrinsics k = eurocCam0();
  k.fx = 0.0;
  EXPECT_THROW(CameraModel{k}, InvalidArgument);
  k = eurocCam0();
  k.width = 0;
  EXPECT_THROW(CameraModel{k}, InvalidArgument);
  k = eurocCam0();
  k.distortion[1] = std::nan("");
  EXPECT_THROW(CameraModel{k}, InvalidArgument);
}

TEST(CameraModel, InImageHonoursTheBorder) {
  const CameraModel camera(eurocCam0());
  EXPECT_TRUE(camera.inImage({0.0, 0.0}));
  EXPECT_FALSE(camera.inImage({0.0, 0.0}, 1.0));
  EXPECT_TRUE(camera.inImage({751.0, 479.0}));
  EXPECT_FALSE(camera.inImage({751.5, 10.0}));
}

}  // namespace
}  // namespace walkvio::vision
