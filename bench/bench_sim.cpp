// Dataset generator speed (issue 3): a 60 s sequence with images (square path, large motion,
// the CLI's defaults) generated and written to disk. Target: <= 60 s wall time on the 2-core
// reference machine. Run: build/bench/walkvio_bench_sim [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "walkvio/legs/leg_kinematics.hpp"
#include "walkvio/odometry/robot_config_yaml.hpp"
#include "walkvio/sim/dataset_writer.hpp"
#include "walkvio/sim/generator.hpp"
#include "walkvio/sim/motion_profile_yaml.hpp"
#include "walkvio/sim/robot_motion.hpp"

namespace {
namespace fs = std::filesystem;

walkvio::sim::GeneratorConfig benchConfig(double seconds, bool images) {
  const fs::path src(WALKVIO_SOURCE_DIR);
  walkvio::sim::GeneratorConfig c;
  c.duration_s = seconds;
  c.path.shape = walkvio::sim::PathShape::kSquare;
  c.motion_name = "large";
  c.motion = walkvio::sim::loadMotionProfile((src / "config/sim/motion_large.yaml").string());
  c.robot = walkvio::odometry::loadRobotConfig((src / "config/robots/anymal_c.yaml").string());
  c.sensors.camera.enabled = images;
  return c;
}

/// Generates and writes a sequence of state.range(0) seconds; state.range(1) = with images.
void BM_GenerateSequence(benchmark::State& state) {
  const double seconds = static_cast<double>(state.range(0));
  const bool images = state.range(1) != 0;
  const fs::path out = fs::temp_directory_path() / "walkvio_bench_sim";
  for (auto _ : state) {
    fs::remove_all(out);
    const walkvio::sim::Generator gen(benchConfig(seconds, images));
    const walkvio::sim::DatasetWriteSummary s = walkvio::sim::writeDataset(gen, out);
    benchmark::DoNotOptimize(s.num_imu);
    state.counters["frames"] = static_cast<double>(s.num_frames);
  }
  fs::remove_all(out);
  state.counters["sim_s"] = seconds;
}
BENCHMARK(BM_GenerateSequence)
    ->Args({60, 1})
    ->Args({60, 0})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

/// Rendering one stereo frame (both views on two threads), the generator's inner cost.
void BM_RenderStereoFrame(benchmark::State& state) {
  const walkvio::sim::Generator gen(benchConfig(10.0, true));
  std::int64_t k = 60;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gen.renderFrame(k).left.data);
    k = 60 + (k - 59) % 100;
  }
}
BENCHMARK(BM_RenderStereoFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

/// 60 s of robot motion (figure-8, large): the body state at 1 kHz and the joints at 400 Hz,
/// what the IMU and encoder models sample. Target (issue 3): well under 2.5 s.
void BM_RobotMotionSixtySeconds(benchmark::State& state) {
  const fs::path src(WALKVIO_SOURCE_DIR);
  const walkvio::legs::LegKinematics kin(
      walkvio::odometry::loadRobotConfig((src / "config/robots/anymal_c.yaml").string()));
  walkvio::sim::PathConfig path;
  path.shape = walkvio::sim::PathShape::kFigure8;
  const walkvio::sim::MotionProfile profile =
      walkvio::sim::loadMotionProfile((src / "config/sim/motion_large.yaml").string());
  constexpr walkvio::TimeNs kMs = 1'000'000;
  for (auto _ : state) {
    const walkvio::sim::RobotMotion m(path, profile, kin, 60.0, 29);
    double checksum = 0.0;
    for (walkvio::TimeNs t = 0; t <= m.durationNs(); t += kMs) checksum += m.body(t).a_world_body.z();
    for (walkvio::TimeNs t = 0; t <= m.durationNs(); t += 2500 * 1000) {
      checksum += m.jointPositions(t).sum();
    }
    benchmark::DoNotOptimize(checksum);
  }
}
BENCHMARK(BM_RobotMotionSixtySeconds)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
