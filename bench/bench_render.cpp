// Renderer speed: one 640x480 mono8 image (supersample 2, no motion blur) of the default courtyard,
// cycling through camera poses on the 3.8 m circle path (0.6 m high, pitched down 10 deg).
// Argument: supersampling factor. Run with --benchmark_repetitions=N to get the median.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "walkvio/core/math.hpp"
#include "walkvio/core/se3.hpp"
#include "walkvio/sim/render.hpp"
#include "walkvio/sim/world.hpp"

namespace {

using walkvio::kPi;

walkvio::Se3 circlePose(double angle) {
  constexpr double kRadiusM = 3.8;
  constexpr double kHeightM = 0.6;
  constexpr double kPitchRad = 10.0 * kPi / 180.0;
  const double yaw = angle + kPi / 2.0;
  Eigen::Matrix3d R_world_level;
  R_world_level.col(0) = Eigen::Vector3d(std::sin(yaw), -std::cos(yaw), 0.0);  // right
  R_world_level.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);                      // down
  R_world_level.col(2) = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);   // forward
  const Eigen::Matrix3d R_level_cam = Eigen::AngleAxisd(-kPitchRad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return walkvio::Se3(R_world_level * R_level_cam,
                      Eigen::Vector3d(kRadiusM * std::cos(angle), kRadiusM * std::sin(angle), kHeightM));
}

void BM_RenderImage(benchmark::State& state) {
  const auto world = walkvio::sim::World::generate(walkvio::sim::WorldConfig{}, 1);
  walkvio::sim::RenderConfig config;
  config.supersample = static_cast<int>(state.range(0));
  const walkvio::sim::Renderer renderer(world, config);
  const walkvio::sim::PinholeCamera camera;
  std::vector<walkvio::Se3> poses;
  for (int k = 0; k < 20; ++k) poses.push_back(circlePose(2.0 * kPi * k / 20.0));
  std::size_t k = 0;
  for (auto _ : state) {
    cv::Mat image = renderer.render({poses[k % poses.size()]}, camera);
    benchmark::DoNotOptimize(image.data);
    ++k;
  }
}
BENCHMARK(BM_RenderImage)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
// Two images at once on two threads (a stereo pair): wall time per image should stay close to the
// single-thread time, since the renderer shares no mutable state.
BENCHMARK(BM_RenderImage)->Arg(2)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
