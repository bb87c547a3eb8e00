// Front-end speed on one core (cv::setNumThreads(1)): the whole stereo frame (640x480,
// max_cnt 150, default options) through FeatureTracker::track, and its stages one by one on the
// same inputs. Frames are rendered once from the simulator's courtyard along a walk (2 cm and
// 0.5 deg yaw per frame, with wobble) and played forwards and backwards so the motion stays
// smooth; stamps always increase. Every benchmark runs on the clean renders (noise:0) and on the
// renders with Gaussian pixel noise of 1 grey level (noise:1, fixed seeds), as a camera gives and
// as the accuracy test uses: noise adds corner candidates and KLT iterations. The stage benchmarks
// replay what the tracker saw on one pass over that sequence: the features of frame k-1 tracked
// into frame k, the mask and detection of frame k, the left-to-right matching of frame k (with the
// disparity predictions of k-1). Counters per call over all timed calls: median_ms / p99_ms (wall
// clock), median_cpu_ms / p99_cpu_ms (CPU time of the thread, which the load of other jobs barely
// touches), and for the frame benchmarks features and stereo_matches per frame.
// StereoFramePredicted passes the true rotation since the previous frame to track() (the
// gyro-predicted KLT). Run: walkvio_bench_micro --benchmark_filter=Frontend
// --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>
#include <time.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "walkvio/core/math.hpp"
#include "walkvio/sim/render.hpp"
#include "walkvio/sim/world.hpp"
#include "walkvio/vision/feature_detection.hpp"
#include "walkvio/vision/feature_tracker.hpp"
#include "walkvio/vision/klt_tracking.hpp"
#include "walkvio/vision/outlier_rejection.hpp"

namespace {

namespace vision = walkvio::vision;
using walkvio::kPi;

constexpr int kRenderedFrames = 24;
constexpr walkvio::TimeNs kFramePeriodNs = 50'000'000;

walkvio::Se3 walkPose(int k) {
  const double yaw_rate = 0.5 * kPi / 180.0;
  const double radius = 0.02 / yaw_rate;
  const double yaw = yaw_rate * k;
  const double phase = 2.0 * kPi * k / 8.0;
  const double wobble = 0.5 * kPi / 180.0;
  Eigen::Matrix3d R_world_level;
  R_world_level.col(0) = Eigen::Vector3d(std::sin(yaw), -std::cos(yaw), 0.0);
  R_world_level.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
  R_world_level.col(2) = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Matrix3d R_level_cam =
      (Eigen::AngleAxisd(-10.0 * kPi / 180.0 + wobble * std::sin(phase), Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(wobble * std::cos(phase), Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  return walkvio::Se3(R_world_level * R_level_cam,
                      Eigen::Vector3d(-1.0 + radius * std::sin(yaw), -1.0 - radius * std::cos(yaw),
                                      0.6 + 0.01 * std::sin(phase)));
}

walkvio::Se3 rig() {
  return walkvio::Se3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
}

vision::CameraModel simCamera() {
  const walkvio::sim::PinholeCamera sim;
  return vision::CameraModel(
      vision::pinholeIntrinsics(sim.width, sim.height, sim.fx, sim.fy, sim.cx, sim.cy));
}

/// Index into the ping-pong sequence 0, 1, ..., n-1, n-2, ..., 1, 0, 1, ...
std::size_t pingPong(std::size_t i, std::size_t n) {
  const std::size_t period = 2 * (n - 1);
  const std::size_t j = i % period;
  return j < n ? j : period - j;
}

cv::Point2f toCv(const Eigen::Vector2d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

/// The inputs of each stage in frame k of one pass, as the tracker saw them.
struct StageInputs {
  std::size_t image_prev = 0, image = 0;           // rendered frame indices of k-1 and k
  std::vector<cv::Point2f> features_prev;          // all features of k-1 (temporal KLT input)
  std::vector<cv::Point2f> tracked_prev, tracked;  // tracked k-1 -> k (RANSAC input)
  std::vector<int> tracked_lengths;                // mask input
  int wanted = 0;                                  // max_cnt minus the tracked features
  std::vector<cv::Point2f> features;               // all features of k (stereo input)
  std::vector<cv::Point2f> right_guess;            // uv + disparity at k-1
  std::vector<bool> has_guess;
};

/// image + N(0, sigma^2) grey levels, rounded and saturated to 8 bits.
cv::Mat withNoise(const cv::Mat& image, double sigma, std::uint64_t seed) {
  if (sigma <= 0.0) return image;
  cv::Mat noise(image.size(), CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  cv::Mat sum;
  image.convertTo(sum, CV_32FC1);
  sum += noise;
  cv::Mat out;
  sum.convertTo(out, CV_8UC1);
  return out;
}

struct Scene {
  std::vector<cv::Mat> left, right;
  std::vector<vision::ImagePyramid> left_pyramids, right_pyramids;
  std::vector<StageInputs> stages;

  explicit Scene(double noise_sigma) {
    const auto world = walkvio::sim::World::generate(walkvio::sim::WorldConfig{}, 1);
    const walkvio::sim::Renderer renderer(world, walkvio::sim::RenderConfig{});
    const walkvio::sim::PinholeCamera camera;
    const vision::TrackerOptions options;
    for (int k = 0; k < kRenderedFrames; ++k) {
      const auto seed = static_cast<std::uint64_t>(k);
      left.push_back(withNoise(renderer.render({walkPose(k)}, camera), noise_sigma, 1000 + seed));
      right.push_back(
          withNoise(renderer.render({walkPose(k) * rig()}, camera), noise_sigma, 2000 + seed));
      left_pyramids.emplace_back();
      right_pyramids.emplace_back();
      vision::buildPyramid(left.back(), options, left_pyramids.back());
      vision::buildPyramid(right.back(), options, right_pyramids.back());
    }
    // One pass over the ping-pong sequence (after the first frame, which only detects).
    vision::FeatureTracker tracker(options, simCamera(), simCamera(), rig());
    std::size_t image_prev = 0;
    vision::FrameFeatures prev = tracker.track(0, left[0], right[0]);
    const std::size_t period = 2 * (left.size() - 1);
    for (std::size_t i = 1; i <= period; ++i) {
      const std::size_t image = pingPong(i, left.size());
      vision::FrameFeatures frame = tracker.track(static_cast<walkvio::TimeNs>(i) * kFramePeriodNs,
                                                  left[image], right[image]);
      StageInputs s;
      s.image_prev = image_prev;
      s.image = image;
      std::map<std::uint64_t, const vision::FeatureObservation*> by_id;
      for (const auto& f : prev.features) {
        s.features_prev.push_back(toCv(f.uv_left));
        by_id[f.id] = &f;
      }
      for (const auto& f : frame.features) {
        const cv::Point2f uv = toCv(f.uv_left);
        s.features.push_back(uv);
        const auto it = by_id.find(f.id);
        const bool guess = it != by_id.end() && it->second->has_right;
        s.has_guess.push_back(guess);
        s.right_guess.push_back(guess ? uv + toCv(it->second->uv_right - it->second->uv_left) : uv);
        if (f.track_length < 2) continue;
        s.tracked.push_back(uv);
        s.tracked_prev.push_back(toCv(f.uv_left_prev));
        s.tracked_lengths.push_back(f.track_length);
      }
      s.wanted = options.max_cnt - static_cast<int>(s.tracked.size());
      stages.push_back(std::move(s));
      prev = std::move(frame);
      image_prev = image;
    }
  }
};

/// The scene of a benchmark: state.range(0) = 0 clean, 1 with noise.
const Scene& scene(const benchmark::State& state) {
  static const Scene kClean(0.0);  // rendered once per process
  static const Scene kNoisy(1.0);
  return state.range(0) == 0 ? kClean : kNoisy;
}

/// CPU time of the calling thread [ms]: with one OpenCV thread, the front end's own compute time
/// even on a machine shared with other jobs.
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

/// Per-call wall and CPU times, reported as median and p99 counters.
class CallTimes {
 public:
  template <typename F>
  void time(F&& call) {
    const double cpu_start = threadCpuMs();
    const auto start = std::chrono::steady_clock::now();
    call();
    const auto stop = std::chrono::steady_clock::now();
    cpu_ms_.push_back(threadCpuMs() - cpu_start);
    wall_ms_.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }

  void report(benchmark::State& state) const {
    if (wall_ms_.empty()) return;
    state.counters["median_ms"] = at(wall_ms_, 0.5);
    state.counters["p99_ms"] = at(wall_ms_, 0.99);
    state.counters["median_cpu_ms"] = at(cpu_ms_, 0.5);
    state.counters["p99_cpu_ms"] = at(cpu_ms_, 0.99);
  }

  std::size_t calls() const { return wall_ms_.size(); }

 private:
  static double at(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  }
  std::vector<double> wall_ms_, cpu_ms_;
};

/// The full frame; with predict, track() gets the true rotation of the left camera since the
/// previous frame (a perfect gyro).
void runFrontend(benchmark::State& state, bool stereo, bool predict) {
  cv::setNumThreads(1);
  const Scene& s = scene(state);
  vision::FeatureTracker tracker(vision::TrackerOptions{}, simCamera(), simCamera(), rig());
  std::size_t i = 0, k_prev = 0;
  walkvio::TimeNs t_ns = 0;
  const cv::Mat no_image;
  tracker.track(t_ns, s.left[0], s.right[0]);  // warm up: the first frame only detects
  CallTimes times;
  double features = 0.0, matches = 0.0;
  for (auto _ : state) {
    ++i;
    t_ns += kFramePeriodNs;
    const std::size_t k = pingPong(i, s.left.size());
    const Eigen::Matrix3d R_cam_cur_prev = walkPose(static_cast<int>(k)).rotation().transpose() *
                                           walkPose(static_cast<int>(k_prev)).rotation();
    const cv::Mat& right = stereo ? s.right[k] : no_image;
    vision::FrameFeatures frame;
    times.time([&] {
      frame = predict ? tracker.track(t_ns, s.left[k], right, R_cam_cur_prev)
                      : tracker.track(t_ns, s.left[k], right);
    });
    features += static_cast<double>(frame.features.size());
    matches += frame.stats.num_stereo;
    benchmark::DoNotOptimize(frame.features.data());
    k_prev = k;
  }
  times.report(state);
  state.counters["features"] = features / static_cast<double>(times.calls());
  state.counters["stereo_matches"] = matches / static_cast<double>(times.calls());
}

/// Runs `stage(scene, inputs)` on the recorded frames in turn.
template <typename F>
void runStage(benchmark::State& state, F&& stage) {
  cv::setNumThreads(1);
  const Scene& s = scene(state);
  CallTimes times;
  std::size_t i = 0;
  for (auto _ : state) {
    const StageInputs& inputs = s.stages[i++ % s.stages.size()];
    times.time([&] { stage(s, inputs); });
  }
  times.report(state);
}

void BM_FrontendStereoFrame(benchmark::State& state) { runFrontend(state, true, false); }
void BM_FrontendMonoFrame(benchmark::State& state) { runFrontend(state, false, false); }
void BM_FrontendStereoFramePredicted(benchmark::State& state) { runFrontend(state, true, true); }

/// Pyramid with gradients of one image (done twice per stereo frame).
void BM_FrontendPyramid(benchmark::State& state) {
  const vision::TrackerOptions options;
  vision::ImagePyramid pyramid;
  runStage(state, [&](const Scene& sc, const StageInputs& in) {
    vision::buildPyramid(sc.left[in.image], options, pyramid);
    benchmark::DoNotOptimize(pyramid.levels.data());
  });
}

/// Frame-to-frame KLT of every feature of k-1 with the forward-backward check.
void BM_FrontendKltTemporal(benchmark::State& state) {
  const vision::TrackerOptions options;
  runStage(state, [&](const Scene& sc, const StageInputs& in) {
    const vision::KltResult r = vision::trackKlt(
        sc.left_pyramids[in.image_prev], sc.left_pyramids[in.image], in.features_prev, options);
    benchmark::DoNotOptimize(r.points.data());
  });
}

/// RANSAC on F over the tracked features (pinhole: pixels are undistorted pixels).
void BM_FrontendRansac(benchmark::State& state) {
  const vision::TrackerOptions options;
  runStage(state, [&](const Scene&, const StageInputs& in) {
    const std::vector<bool> inlier = vision::fundamentalInliers(
        in.tracked_prev, in.tracked, options.F_threshold, options.ransac_confidence);
    benchmark::DoNotOptimize(inlier.size());
  });
}

/// Minimum-distance mask of the tracked features and Shi-Tomasi detection in the free area.
void BM_FrontendDetection(benchmark::State& state) {
  const vision::TrackerOptions options;
  vision::CornerDetector detector;
  cv::Mat mask;
  runStage(state, [&](const Scene& sc, const StageInputs& in) {
    const cv::Mat& image = sc.left[in.image];
    vision::applyMinDistanceMask(in.tracked, in.tracked_lengths, options.min_dist, image.size(),
                                 mask);
    const std::vector<cv::Point2f> corners = detector.detect(image, mask, in.wanted, options);
    benchmark::DoNotOptimize(corners.data());
  });
}

/// Detection of all max_cnt corners in an empty image (the first frame, or after a reset).
void BM_FrontendDetectionFullImage(benchmark::State& state) {
  const vision::TrackerOptions options;
  vision::CornerDetector detector;
  runStage(state, [&](const Scene& sc, const StageInputs& in) {
    const std::vector<cv::Point2f> corners =
        detector.detect(sc.left[in.image], cv::Mat(), options.max_cnt, options);
    benchmark::DoNotOptimize(corners.data());
  });
}

/// Left-to-right KLT of every feature of k with back-check (predicted from k-1 where matched).
void BM_FrontendStereoMatching(benchmark::State& state) {
  const vision::TrackerOptions options;
  runStage(state, [&](const Scene& sc, const StageInputs& in) {
    const vision::KltResult r = vision::trackKltPredicted(
        sc.left_pyramids[in.image], sc.right_pyramids[in.image], in.features, in.right_guess,
        in.has_guess, options.stereo_predicted_levels, options);
    benchmark::DoNotOptimize(r.points.data());
  });
}

/// CLAHE of one image (only with equalize, e.g. VINS-Fusion's EuRoC setting).
void BM_FrontendClahe(benchmark::State& state) {
  const vision::TrackerOptions options;
  const cv::Ptr<cv::CLAHE> clahe = cv::createCLAHE(
      options.clahe_clip_limit, cv::Size(options.clahe_tile_grid, options.clahe_tile_grid));
  cv::Mat out;
  runStage(state, [&](const Scene& sc, const StageInputs& in) {
    clahe->apply(sc.left[in.image], out);
    benchmark::DoNotOptimize(out.data);
  });
}

BENCHMARK(BM_FrontendStereoFrame)
    ->ArgName("noise")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(BM_FrontendStereoFramePredicted)
    ->ArgName("noise")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK(BM_FrontendMonoFrame)
    ->ArgName("noise")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK(BM_FrontendPyramid)
    ->ArgName("noise")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK(BM_FrontendKltTemporal)
    ->ArgName("noise")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK(BM_FrontendRansac)
    ->ArgName("noise")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK(BM_FrontendDetection)
    ->ArgName("noise")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK(BM_FrontendDetectionFullImage)
    ->ArgName("noise")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK(BM_FrontendStereoMatching)
    ->ArgName("noise")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK(BM_FrontendClahe)
    ->ArgName("noise")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

}  // namespace
