// walkvio run: the estimator on a dataset folder.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/io/trajectory_io.hpp"
#include "walkvio/odometry/run_dataset.hpp"
#include "walkvio/odometry/run_stats.hpp"
#ifdef WALKVIO_WITH_ROS
#include "walkvio/ros/bag_dataset.hpp"
#endif

namespace walkvio::apps {

namespace {

struct RunArgs {
  std::string dataset;
  std::string out;
  std::string mode = "vio";
  std::string config;
  std::string robot;
  std::string stats;
  double max_seconds = -1.0;
  bool threaded = false;
  int prefetch = 4;
  std::string ros_config;  ///< bags only (docs/ros.md)
};

/// Progress on a terminal: a \r line every 2 %; in a pipe: a line every 10 %.
class Progress {
 public:
  Progress() : tty_(isatty(2) != 0) {}
  void update(double fraction) {
    const int percent = static_cast<int>(100.0 * fraction);
    const int step = tty_ ? 2 : 10;
    if (percent / step == last_ / step) return;
    last_ = percent;
    if (tty_) {
      std::cerr << "\rrun: " << percent << " %" << std::flush;
    } else {
      std::cerr << "run: " << percent << " %\n";
    }
  }
  void done() {
    if (tty_) std::cerr << "\rrun: 100 %\n";
  }

 private:
  bool tty_;
  int last_ = -1;
};

int runDataset(const RunArgs& args) {
  odometry::RunRequest request;
  request.dataset = args.dataset;
  request.mode = odometry::runModeFromString(args.mode);
  request.config = args.config;
  request.robot_config = args.robot;
  request.data_dir = dataDir().string();
  request.max_seconds = args.max_seconds;
  request.threaded = args.threaded;
  request.prefetch_frames = static_cast<std::size_t>(args.prefetch);
  Progress progress;
  odometry::MemoryTrace memory;  // RSS after each frame fed (on_progress is called once per frame)
  request.on_progress = [&progress, &memory](double fraction) {
    progress.update(fraction);
    if (const auto rss = odometry::residentSetSizeMb()) memory.rss_mb_per_frame.push_back(*rss);
  };
  const bool bag = std::filesystem::path(args.dataset).extension() == ".bag";
#ifdef WALKVIO_WITH_ROS
  const odometry::RunOutput output =
      bag ? ros::runBag(request, args.ros_config) : odometry::runDataset(request);
#else
  if (bag) throw InvalidArgument(args.dataset + ": bags need a build with WALKVIO_WITH_ROS=ON");
  const odometry::RunOutput output = odometry::runDataset(request);
#endif
  progress.done();
  memory.rss_mb_final = odometry::residentSetSizeMb();
  io::writeTumTrajectory(args.out, output.trajectory);
  log::info("wrote {} poses to {} ({} frames, {:.1f} s of data in {:.1f} s, {} resets)",
            output.trajectory.size(), args.out, output.frames.size(), output.data_s, output.wall_s,
            output.resets);
  if (!args.stats.empty()) {
    std::ofstream out(args.stats);
    if (!out) throw Error(args.stats + ": cannot open for writing");
    out << odometry::runStatsJson(request, output, &memory).dump(1) << "\n";
  }
  return 0;
}

}  // namespace

Command addRunCommand(CLI::App& root) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* app = root.add_subcommand("run", "Run the estimator on a dataset folder");
  app->add_option("--dataset", args->dataset, "Dataset folder (EuRoC/ASL layout) or a ROS1 .bag")
      ->required();
  app->add_option("--out", args->out, "Output trajectory (TUM: t x y z qx qy qz qw)")->required();
  app->add_option("--mode", args->mode, "vio, vio-leg, walk-vio or leg-inertial")
      ->check(CLI::IsMember({"vio", "vio-leg", "walk-vio", "leg-inertial"}))
      ->capture_default_str();
  app->add_option("--config", args->config,
                  "Estimator configuration: ours (config/estimator.yaml) or a VINS-Fusion file");
  app->add_option("--robot", args->robot,
                  "Robot config YAML (default: config/robots/<leg0/sensor.yaml robot_model>.yaml)");
  app->add_option("--stats", args->stats, "Write per-frame statistics as JSON");
  app->add_option("--max-seconds", args->max_seconds, "Stop after this many seconds of data");
  app->add_flag("--threaded", args->threaded,
                "Front end and estimator in two threads (as config pipeline.threaded: true)");
  app->add_option("--prefetch", args->prefetch,
                  "Stereo frames a reader thread decodes ahead (0: decode in the pipeline's thread)")
      ->check(CLI::Range(0, 64));
  app->add_option("--ros-config", args->ros_config,
                  "Topics and calibration of a .bag dataset (default: <stem>.ros.yaml beside it)");
  return {app, [args] { return runDataset(*args); }};
}

}  // namespace walkvio::apps
