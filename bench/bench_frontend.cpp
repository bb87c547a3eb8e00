// Front-end speed: one stereo frame (640x480, max_cnt 150, default options) through
// FeatureTracker::track on one core (cv::setNumThreads(1)). Frames are rendered once from the
// simulator's courtyard along a walk (2 cm and 0.5 deg yaw per frame, with wobble) and played
// forwards and backwards so the motion stays smooth; stamps always increase.
// Counters per frame over all timed frames: median_ms / p99_ms (wall clock), median_cpu_ms /
// p99_cpu_ms (CPU time of the thread), features, stereo_matches.
// Run: walkvio_bench_micro --benchmark_filter=Frontend --benchmark_repetitions=5

#include <benchmark/benchmark.h>
#include <time.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "walkvio/sim/render.hpp"
#include "walkvio/sim/world.hpp"
#include "walkvio/vision/feature_tracker.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kRenderedFrames = 24;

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

struct StereoFrames {
  std::vector<cv::Mat> left, right;
};

StereoFrames renderFrames() {
  const auto world = walkvio::sim::World::generate(walkvio::sim::WorldConfig{}, 1);
  const walkvio::sim::Renderer renderer(world, walkvio::sim::RenderConfig{});
  const walkvio::sim::PinholeCamera camera;
  const walkvio::Se3 T_cam0_cam1(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
  StereoFrames frames;
  for (int k = 0; k < kRenderedFrames; ++k) {
    frames.left.push_back(renderer.render({walkPose(k)}, camera));
    frames.right.push_back(renderer.render({walkPose(k) * T_cam0_cam1}, camera));
  }
  return frames;
}

walkvio::vision::CameraModel simCamera() {
  const walkvio::sim::PinholeCamera sim;
  return walkvio::vision::CameraModel(
      walkvio::vision::pinholeIntrinsics(sim.width, sim.height, sim.fx, sim.fy, sim.cx, sim.cy));
}

/// CPU time of the calling thread [ms]: with one OpenCV thread, the front end's own compute time
/// even on a machine shared with other jobs.
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

/// Index into the ping-pong sequence 0, 1, ..., n-1, n-2, ..., 1, 0, 1, ...
std::size_t pingPong(std::size_t i, std::size_t n) {
  const std::size_t period = 2 * (n - 1);
  const std::size_t j = i % period;
  return j < n ? j : period - j;
}

void runFrontend(benchmark::State& state, bool stereo) {
  cv::setNumThreads(1);
  static const StereoFrames kFrames = renderFrames();  // rendered once per process
  const StereoFrames& frames = kFrames;
  const walkvio::vision::CameraModel camera = simCamera();
  const walkvio::Se3 T_cam0_cam1(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.05, 0.0, 0.0));
  walkvio::vision::FeatureTracker tracker(walkvio::vision::TrackerOptions{}, camera, camera,
                                          T_cam0_cam1);
  std::size_t i = 0;
  walkvio::TimeNs t_ns = 0;
  const cv::Mat no_image;
  // Warm up: the first frame only detects.
  tracker.track(t_ns, frames.left[0], frames.right[0]);
  std::vector<double> frame_ms, frame_cpu_ms;
  double features = 0.0, matches = 0.0;
  for (auto _ : state) {
    ++i;
    t_ns += 50'000'000;
    const std::size_t k = pingPong(i, frames.left.size());
    const double cpu_start = threadCpuMs();
    const auto start = std::chrono::steady_clock::now();
    const walkvio::vision::FrameFeatures frame =
        tracker.track(t_ns, frames.left[k], stereo ? frames.right[k] : no_image);
    const auto stop = std::chrono::steady_clock::now();
    frame_cpu_ms.push_back(threadCpuMs() - cpu_start);
    frame_ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    features += static_cast<double>(frame.features.size());
    matches += frame.stats.num_stereo;
    benchmark::DoNotOptimize(frame.features.data());
  }
  const auto at = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  state.counters["median_ms"] = at(frame_ms, 0.5);
  state.counters["p99_ms"] = at(frame_ms, 0.99);
  state.counters["median_cpu_ms"] = at(frame_cpu_ms, 0.5);
  state.counters["p99_cpu_ms"] = at(frame_cpu_ms, 0.99);
  state.counters["features"] = features / static_cast<double>(frame_ms.size());
  state.counters["stereo_matches"] = matches / static_cast<double>(frame_ms.size());
}

void BM_FrontendStereoFrame(benchmark::State& state) { runFrontend(state, true); }
void BM_FrontendMonoFrame(benchmark::State& state) { runFrontend(state, false); }

BENCHMARK(BM_FrontendStereoFrame)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_FrontendMonoFrame)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
