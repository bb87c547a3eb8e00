// The tracker on the real EuRoC V1_01 excerpt (95 stereo frames, 752x480, the MAV at rest) with
// the shipped calibration: feature counts per frame and the epipolar error of stereo matches
// (pixels of the left image, undistorted points, E from T_BS of cam0 and cam1).

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "support/fixtures.hpp"
#include "support/sample_stats.hpp"
#include "walkvio/odometry/camera_yaml.hpp"
#include "walkvio/io/euroc_images.hpp"
#include "walkvio/vision/feature_tracker.hpp"
#include "walkvio/vision/stereo_geometry.hpp"

namespace walkvio::vision {
namespace {

using walkvio::testing::percentile;

namespace fs = std::filesystem;

struct EurocResult {
  int frames = 0;
  int min_features = 1 << 30;
  int min_tracked = 1 << 30;  // frames after the first
  double mean_stereo = 0.0;
  TrackerStats totals;
  std::vector<double> epipolar_px;
};

EurocResult runEuroc(const fs::path& dir, const TrackerOptions& options) {
  const fs::path mav0 = dir / "mav0";
  const CameraCalibration cam0 = odometry::readEurocCameraYaml((mav0 / "cam0" / "sensor.yaml").string());
  const CameraCalibration cam1 = odometry::readEurocCameraYaml((mav0 / "cam1" / "sensor.yaml").string());
  const Se3 T_cam0_cam1 = stereoExtrinsics(*cam0.T_body_cam, *cam1.T_body_cam);
  const Eigen::Matrix3d E = essentialMatrix(T_cam0_cam1.inverse());
  const CameraModel left(cam0.intrinsics), right(cam1.intrinsics);
  FeatureTracker tracker(options, left, right, T_cam0_cam1);

  EurocResult result;
  double stereo_sum = 0.0;
  for (const io::StereoImageEntry& entry : io::readEurocStereoImages(dir.string()).frames) {
    const cv::Mat l = cv::imread(entry.left_path, cv::IMREAD_GRAYSCALE);
    const cv::Mat r = cv::imread(entry.right_path, cv::IMREAD_GRAYSCALE);
    const FrameFeatures frame = tracker.track(entry.t_ns, l, r);
    EXPECT_EQ(frame.status, FrameStatus::kOk);
    EXPECT_EQ(frame.right_status, FrameStatus::kOk);
    result.min_features = std::min(result.min_features, static_cast<int>(frame.features.size()));
    if (result.frames > 0)
      result.min_tracked = std::min(result.min_tracked, frame.num_motion_features);
    stereo_sum += frame.stats.num_stereo;
    result.totals.num_rejected_stereo_flow_back += frame.stats.num_rejected_stereo_flow_back;
    result.totals.num_rejected_stereo_check += frame.stats.num_rejected_stereo_check;
    result.totals.num_rejected_flow_back += frame.stats.num_rejected_flow_back;
    result.totals.num_rejected_ransac += frame.stats.num_rejected_ransac;
    result.totals.num_lost_klt += frame.stats.num_lost_klt;
    for (const FeatureObservation& f : frame.features) {
      if (!f.has_right) continue;
      result.epipolar_px.push_back(
          epipolarErrorPx(E, f.xy_left, f.xy_right, cam0.intrinsics.fx, cam0.intrinsics.fy));
    }
    ++result.frames;
  }
  result.mean_stereo = stereo_sum / std::max(1, result.frames);
  return result;
}

TEST(TrackerEuroc, FeatureCountsAndStereoEpipolarErrorUnderTheShippedCalibration) {
  const fs::path dir = walkvio::testing::fixturesDir() / "euroc_v101_micro";
  WALKVIO_REQUIRE_FIXTURE(dir);
  TrackerOptions options;
  options.equalize = true;  // VINS-Fusion's EuRoC config; the excerpt's images are dark
  const EurocResult r = runEuroc(dir, options);
  std::cout << "[euroc] frames " << r.frames << ", min features " << r.min_features
            << ", min tracked " << r.min_tracked << ", mean stereo matches " << r.mean_stereo
            << ", epipolar error median " << percentile(r.epipolar_px, 0.5) << " px, p90 "
            << percentile(r.epipolar_px, 0.9) << " px (n " << r.epipolar_px.size()
            << "); rejected over the sequence: stereo flow-back "
            << r.totals.num_rejected_stereo_flow_back << ", stereo check "
            << r.totals.num_rejected_stereo_check << ", temporal flow-back "
            << r.totals.num_rejected_flow_back << ", RANSAC " << r.totals.num_rejected_ransac
            << ", KLT lost " << r.totals.num_lost_klt << "\n";
  EXPECT_EQ(r.frames, 95);
  EXPECT_GE(r.min_features, 100);
  EXPECT_GE(r.min_tracked, 100);
  // Measured 74 of 150: features on the near floor (disparity 50-100 px, slanted) fail the
  // left-right flow-back check. A regression guard, not a requirement of the issue.
  EXPECT_GE(r.mean_stereo, 60.0);
  EXPECT_LE(percentile(r.epipolar_px, 0.5), 0.5);
}

}  // namespace
}  // namespace walkvio::vision
