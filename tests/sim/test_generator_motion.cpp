// Images of the six paper sequences ({square, circle, figure8} x {small, large}), a few seconds
// each: enough Shi-Tomasi corners with VINS-Fusion's settings, and the large walking motion shakes
// the image at least 3x as much as the small one (the paper's c_xx + c_yy of the mean feature
// motion over windows of 10 frames).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "test_generator_support.hpp"

namespace walkvio::sim {
namespace {
using testing::testConfig;

constexpr double kSeconds = 6.0;              // 1 s stand + 2 s speed ramp + 3 s at cruise speed
constexpr std::int64_t kFirstWalkFrame = 60;  // t = 3 s: cruise speed, full wobble
constexpr int kWindow = 10;

struct SequenceImages {
  int frames = 0;
  int frames_with_150_corners = 0;
  double mean_window_cov = 0.0;  ///< mean over windows of c_xx + c_yy [px^2]
};

SequenceImages analyse(const std::string& path, const std::string& motion) {
  const Generator gen(testConfig(path, motion, kSeconds, true));
  const CameraRig& rig = gen.cameraRig();
  const std::int64_t n = gen.durationNs() / rig.periodNs() + 1;
  SequenceImages out;
  std::vector<Eigen::Vector2d> d;  // mean feature motion per walking frame
  cv::Mat prev;
  for (std::int64_t k = 0; k < n; ++k) {
    std::vector<Se3> poses;
    for (const TimeNs t : rig.exposureTimes(k * rig.periodNs())) {
      poses.push_back(gen.motion().body(std::clamp<TimeNs>(t, 0, gen.durationNs())).T_world_body);
    }
    const cv::Mat img = rig.renderView(*gen.renderer(), poses, 0, gen.cameraSeed(), k);
    std::vector<cv::Point2f> corners;
    cv::goodFeaturesToTrack(img, corners, 150, 0.01, 30);
    ++out.frames;
    out.frames_with_150_corners += corners.size() >= 150 ? 1 : 0;
    if (k > kFirstWalkFrame) {
      std::vector<cv::Point2f> prev_corners, next;
      cv::goodFeaturesToTrack(prev, prev_corners, 150, 0.01, 30);
      std::vector<unsigned char> status;
      std::vector<float> err;
      cv::calcOpticalFlowPyrLK(prev, img, prev_corners, next, status, err);
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      int tracked = 0;
      for (std::size_t i = 0; i < status.size(); ++i) {
        if (!status[i]) continue;
        sum += Eigen::Vector2d(next[i].x - prev_corners[i].x, next[i].y - prev_corners[i].y);
        ++tracked;
      }
      EXPECT_GT(tracked, 50) << path << " " << motion << " frame " << k;
      d.push_back(sum / std::max(tracked, 1));
    }
    prev = img;
  }
  // c_xx + c_yy = sum over the window of the centred squares, averaged over sliding windows.
  int windows = 0;
  for (std::size_t s = 0; s + kWindow <= d.size(); ++s) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int i = 0; i < kWindow; ++i) mean += d[s + static_cast<std::size_t>(i)];
    mean /= kWindow;
    double c = 0.0;
    for (int i = 0; i < kWindow; ++i)
      c += (d[s + static_cast<std::size_t>(i)] - mean).squaredNorm();
    out.mean_window_cov += c;
    ++windows;
  }
  out.mean_window_cov /= std::max(windows, 1);
  return out;
}

class PaperSequence : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperSequence, CornersEverywhereAndLargeMotionShakesTheImageMore) {
  const std::string path = GetParam();
  const SequenceImages small = analyse(path, "small");
  const SequenceImages large = analyse(path, "large");
  for (const SequenceImages* s : {&small, &large}) {
    EXPECT_GE(s->frames_with_150_corners, 0.95 * s->frames)
        << path << ": " << s->frames_with_150_corners << " of " << s->frames
        << " frames have 150 corners";
  }
  RecordProperty("cov_small_px2", std::to_string(small.mean_window_cov));
  RecordProperty("cov_large_px2", std::to_string(large.mean_window_cov));
  std::printf(
      "%s: c_xx + c_yy small %.3f px^2, large %.3f px^2, ratio %.2f; corners>=150 in %d/%d, %d/%d "
      "frames\n",
      path.c_str(), small.mean_window_cov, large.mean_window_cov,
      large.mean_window_cov / small.mean_window_cov, small.frames_with_150_corners, small.frames,
      large.frames_with_150_corners, large.frames);
  EXPECT_GE(large.mean_window_cov, 3.0 * small.mean_window_cov) << path;
}

INSTANTIATE_TEST_SUITE_P(SixSequences, PaperSequence,
                         ::testing::Values("square", "circle", "figure8"));

}  // namespace
}  // namespace walkvio::sim
