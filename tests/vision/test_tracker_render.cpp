// Tracking accuracy on rendered images against the renderer's ground truth. The camera walks a
// gentle left turn (2 cm and 0.5 deg yaw per frame at 20 Hz) with a trot-like wobble (roll and
// pitch +-0.5 deg, height +-1 cm, period 8 frames), 0.6 m above the courtyard's ground, pitched
// down 10 deg; images get Gaussian pixel noise (sigma 1 grey level, fixed seed).
// Ground truth of a track from frame k-1 to k: castRay its frame k-1 pixel to the world point,
// project that point into frame k (skipped when occluded there). Stereo: the right camera sits
// 5 cm to the right; castRay the left pixel and project into the right camera.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "support/sample_stats.hpp"
#include "walkvio/core/math.hpp"
#include "walkvio/sim/render.hpp"
#include "walkvio/sim/world.hpp"
#include "walkvio/vision/camera_model.hpp"
#include "walkvio/vision/feature_tracker.hpp"

namespace walkvio::vision {
namespace {

using walkvio::testing::percentile;

constexpr int kFrames = 40;
constexpr TimeNs kFramePeriodNs = 50'000'000;
constexpr double kBaselineM = 0.05;
constexpr double kWrongTrackPx = 2.0;

Se3 walkPose(int k) {
  const double step_m = 0.02;
  const double yaw_rate = 0.5 * kPi / 180.0;  // per frame
  const double radius = step_m / yaw_rate;
  const double yaw = yaw_rate * k;
  const double phase = 2.0 * kPi * k / 8.0;
  const double wobble = 0.5 * kPi / 180.0;
  // Start at (-1, -radius - 1) heading +x; turn left around (-1, -1).
  const Eigen::Vector3d p_world(-1.0 + radius * std::sin(yaw), -1.0 - radius * std::cos(yaw),
                                0.6 + 0.01 * std::sin(phase));
  Eigen::Matrix3d R_world_level;
  R_world_level.col(0) = Eigen::Vector3d(std::sin(yaw), -std::cos(yaw), 0.0);  // right
  R_world_level.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);                      // down
  R_world_level.col(2) = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);   // forward
  const Eigen::Matrix3d R_level_cam =
      (Eigen::AngleAxisd(-10.0 * kPi / 180.0 + wobble * std::sin(phase), Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(wobble * std::cos(phase), Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  return Se3(R_world_level * R_level_cam, p_world);
}

cv::Mat withNoise(const cv::Mat& image, std::uint64_t seed) {
  cv::Mat noise(image.size(), CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat sum;
  image.convertTo(sum, CV_32FC1);
  sum += noise;
  cv::Mat out;
  sum.convertTo(out, CV_8UC1);
  return out;
}

struct Sequence {
  sim::World world = sim::World::generate(sim::WorldConfig{}, 1);
  sim::Renderer renderer{world, sim::RenderConfig{}};
  sim::PinholeCamera camera;
  std::vector<Se3> T_world_cam0, T_world_cam1;
  std::vector<cv::Mat> left, right;

  Sequence() {
    const Se3 T_cam0_cam1(Eigen::Matrix3d::Identity(), Eigen::Vector3d(kBaselineM, 0.0, 0.0));
    for (int k = 0; k < kFrames; ++k) {
      T_world_cam0.push_back(walkPose(k));
      T_world_cam1.push_back(T_world_cam0.back() * T_cam0_cam1);
      left.push_back(withNoise(renderer.render({T_world_cam0.back()}, camera), 1000 + k));
      right.push_back(withNoise(renderer.render({T_world_cam1.back()}, camera), 2000 + k));
    }
  }

  /// Pixel of world point p in the camera at T_world_cam, if it is the surface seen there.
  std::optional<Eigen::Vector2d> visiblePixel(const Se3& T_world_cam,
                                              const Eigen::Vector3d& p) const {
    const Eigen::Vector3d p_cam = T_world_cam.inverse() * p;
    if (p_cam.z() < 0.1) return std::nullopt;
    const Eigen::Vector2d uv = *CameraModel(camera).project(p_cam);
    if (uv.x() < 0 || uv.y() < 0 || uv.x() > camera.width - 1 || uv.y() > camera.height - 1) {
      return std::nullopt;
    }
    const auto seen = renderer.castRay(T_world_cam, camera, uv);
    if (!seen || (*seen - p).norm() > 0.01 * p_cam.z()) return std::nullopt;  // occluded
    return uv;
  }
};

const Sequence& sequence() {
  static const Sequence kSequence;  // rendered once for all tests of this file
  return kSequence;
}

struct Accuracy {
  std::vector<double> temporal_px, stereo_px;
  int min_tracked = 1 << 30;
  int rejected_ransac = 0;
  double wrongFraction() const {
    const auto wrong = std::count_if(temporal_px.begin(), temporal_px.end(),
                                     [](double e) { return e > kWrongTrackPx; });
    return static_cast<double>(wrong) / static_cast<double>(temporal_px.size());
  }
};

/// Runs the sequence; with predict_rotation, every frame gets the true rotation R_cam_cur_prev
/// (a perfect gyro) as the KLT prediction.
Accuracy run(const TrackerOptions& options, bool predict_rotation = false) {
  const Sequence& s = sequence();
  CameraIntrinsics k;
  k.width = s.camera.width;
  k.height = s.camera.height;
  k.fx = s.camera.fx;
  k.fy = s.camera.fy;
  k.cx = s.camera.cx;
  k.cy = s.camera.cy;
  const CameraModel camera(k);
  const Se3 T_cam0_cam1(Eigen::Matrix3d::Identity(), Eigen::Vector3d(kBaselineM, 0.0, 0.0));
  FeatureTracker tracker(options, camera, camera, T_cam0_cam1);
  Accuracy accuracy;
  for (int f = 0; f < kFrames; ++f) {
    const auto i = static_cast<std::size_t>(f);
    const Eigen::Matrix3d R_cam_cur_prev =
        f == 0 ? Eigen::Matrix3d::Identity()
               : Eigen::Matrix3d(s.T_world_cam0[i].rotation().transpose() *
                                 s.T_world_cam0[i - 1].rotation());
    const FrameFeatures frame =
        predict_rotation ? tracker.track(f * kFramePeriodNs, s.left[i], s.right[i], R_cam_cur_prev)
                         : tracker.track(f * kFramePeriodNs, s.left[i], s.right[i]);
    EXPECT_EQ(frame.status, FrameStatus::kOk);
    accuracy.rejected_ransac += frame.stats.num_rejected_ransac;
    if (f > 0) accuracy.min_tracked = std::min(accuracy.min_tracked, frame.num_motion_features);
    for (const FeatureObservation& obs : frame.features) {
      if (obs.track_length >= 2) {
        const auto p = s.renderer.castRay(s.T_world_cam0[i - 1], s.camera, obs.uv_left_prev);
        const auto uv = p ? s.visiblePixel(s.T_world_cam0[i], *p) : std::nullopt;
        if (uv) accuracy.temporal_px.push_back((obs.uv_left - *uv).norm());
      }
      if (obs.has_right) {
        const auto p = s.renderer.castRay(s.T_world_cam0[i], s.camera, obs.uv_left);
        const auto uv = p ? s.visiblePixel(s.T_world_cam1[i], *p) : std::nullopt;
        if (uv) accuracy.stereo_px.push_back((obs.uv_right - *uv).norm());
      }
    }
  }
  return accuracy;
}

TEST(TrackerRender, TemporalAndStereoTracksMatchTheGroundTruth) {
  const Accuracy a = run(TrackerOptions{});
  std::cout << "[render] temporal: n " << a.temporal_px.size() << ", median "
            << percentile(a.temporal_px, 0.5) << " px, p90 " << percentile(a.temporal_px, 0.9)
            << " px, wrong (> 2 px) " << 100.0 * a.wrongFraction() << " %, min tracked/frame "
            << a.min_tracked << ", RANSAC rejected " << a.rejected_ransac << "\n"
            << "[render] stereo: n " << a.stereo_px.size() << ", median "
            << percentile(a.stereo_px, 0.5) << " px, p90 " << percentile(a.stereo_px, 0.9)
            << " px\n";
  ASSERT_GT(a.temporal_px.size(), 3000u);
  ASSERT_GT(a.stereo_px.size(), 3000u);
  EXPECT_LE(percentile(a.temporal_px, 0.5), 0.3);
  EXPECT_LE(a.wrongFraction(), 0.01);
  EXPECT_GE(a.min_tracked, 120);
  EXPECT_LE(percentile(a.stereo_px, 0.5), 0.3);
}

// The rotation-predicted KLT (gyro prior, shallow pyramid) keeps the accuracy of the full search.
TEST(TrackerRender, RotationPredictedTracksMatchTheGroundTruth) {
  const Accuracy a = run(TrackerOptions{}, true);
  std::cout << "[render] rotation-predicted temporal: n " << a.temporal_px.size() << ", median "
            << percentile(a.temporal_px, 0.5) << " px, p90 " << percentile(a.temporal_px, 0.9)
            << " px, wrong (> 2 px) " << 100.0 * a.wrongFraction() << " %, min tracked/frame "
            << a.min_tracked << "\n";
  ASSERT_GT(a.temporal_px.size(), 3000u);
  EXPECT_LE(percentile(a.temporal_px, 0.5), 0.3);
  EXPECT_LE(a.wrongFraction(), 0.01);
  EXPECT_GE(a.min_tracked, 120);
}

TEST(TrackerRender, RansacDoesNotAddWrongTracks) {
  TrackerOptions without;
  without.ransac = false;
  const Accuracy on = run(TrackerOptions{});
  const Accuracy off = run(without);
  std::cout << "[render] wrong tracks (> 2 px): RANSAC on " << 100.0 * on.wrongFraction()
            << " % of " << on.temporal_px.size() << ", off " << 100.0 * off.wrongFraction()
            << " % of " << off.temporal_px.size() << "\n";
  EXPECT_EQ(off.rejected_ransac, 0);
  EXPECT_LE(on.wrongFraction(), off.wrongFraction() + 1e-3);
}

}  // namespace
}  // namespace walkvio::vision
