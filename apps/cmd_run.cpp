// walkvio run: the estimator on a dataset folder (design sections 5 and 6).
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "command.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/estimator/vio_pipeline.hpp"
#include "walkvio/io/camera_yaml.hpp"
#include "walkvio/io/estimator_config.hpp"
#include "walkvio/io/euroc_images.hpp"
#include "walkvio/io/imu_csv.hpp"
#include "walkvio/io/trajectory_io.hpp"

namespace walkvio::apps {

namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string dataset;
  std::string out;
  std::string mode = "vio";
  std::string config;
  std::string stats;
  double max_seconds = -1.0;
};

fs::path mav0Of(const std::string& dataset) {
  const fs::path d(dataset);
  if (fs::is_directory(d / "mav0")) return d / "mav0";
  if (fs::is_directory(d) && fs::exists(d / "imu0")) return d;
  throw ParseError(dataset, "not a dataset folder (no mav0/ with imu0/ inside)");
}

/// Progress on a terminal: a \r line every 2 %; in a pipe: a line every 10 %.
class Progress {
 public:
  explicit Progress(TimeNs start, TimeNs end) : start_(start), end_(end), tty_(isatty(2) != 0) {}
  void update(TimeNs t) {
    const int percent = static_cast<int>(100.0 * static_cast<double>(t - start_) /
                                         static_cast<double>(std::max<TimeNs>(1, end_ - start_)));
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
  TimeNs start_, end_;
  bool tty_;
  int last_ = -1;
};

int runDataset(const RunArgs& args) {
  if (args.mode != "vio") {
    throw InvalidArgument("--mode " + args.mode +
                          ": not available yet (this build implements vio)");
  }
  const fs::path mav0 = mav0Of(args.dataset);
  const vision::CameraCalibration cal0 =
      io::readEurocCameraYaml((mav0 / "cam0" / "sensor.yaml").string());
  const vision::CameraCalibration cal1 =
      io::readEurocCameraYaml((mav0 / "cam1" / "sensor.yaml").string());
  if (!cal0.T_body_cam || !cal1.T_body_cam) {
    throw ConfigError((mav0 / "cam0" / "sensor.yaml").string(), "T_BS", "missing");
  }
  estimator::EstimatorOptions options;
  options.T_body_cam0 = *cal0.T_body_cam;
  options.T_body_cam1 = *cal1.T_body_cam;
  options.focal_length_px = cal0.intrinsics.fx;
  if (const auto noise = io::readEurocImuNoise((mav0 / "imu0" / "sensor.yaml").string())) {
    options.imu_noise = *noise;
  }
  vision::TrackerOptions tracker_options;
  if (!args.config.empty()) {
    const io::ConfigOverrides overrides =
        io::loadEstimatorConfig(args.config, options, tracker_options);
    if (overrides.T_body_cam0 || overrides.T_body_cam1) {
      log::info("{}: camera extrinsics taken from the config, not the dataset", args.config);
    }
  }
  const vision::CameraModel cam0(cal0.intrinsics), cam1(cal1.intrinsics);
  estimator::VioPipeline pipeline(options, tracker_options, cam0, cam1);

  const std::vector<ImuSample> imu = io::readEurocImu((mav0 / "imu0" / "data.csv").string());
  const io::StereoImageList images = io::readEurocStereoImages(mav0.string());
  if (imu.empty()) throw ParseError((mav0 / "imu0" / "data.csv").string(), "no IMU samples");
  if (images.frames.empty()) throw ParseError((mav0 / "cam0").string(), "no stereo images");

  std::vector<StampedPose> trajectory;
  nlohmann::json frames = nlohmann::json::array();
  int resets = 0;
  pipeline.setFrameCallback([&](const estimator::PipelineFrame& f) {
    const auto& r = f.result;
    if (r.status == estimator::EstimatorStatus::kReset) ++resets;
    if (r.state) trajectory.push_back({r.t_ns, r.state->T_world_body});
    frames.push_back({{"t_ns", r.t_ns},
                      {"status", estimator::toString(r.status)},
                      {"keyframe", r.keyframe},
                      {"frontend_ms", f.frontend_ms},
                      {"solver_ms", r.solver_ms},
                      {"total_ms", f.total_ms},
                      {"solver_iterations", r.solver_iterations},
                      {"features", r.num_features},
                      {"tracked", f.num_tracked},
                      {"stereo", f.num_stereo},
                      {"window_features", r.num_window_features},
                      {"mean_pixel_motion", {f.mean_pixel_motion.x(), f.mean_pixel_motion.y()}},
                      {"message", r.message}});
  });

  const TimeNs t_end = args.max_seconds > 0
                           ? images.frames.front().t_ns + secondsToNs(args.max_seconds)
                           : images.frames.back().t_ns;
  Progress progress(images.frames.front().t_ns, t_end);
  const auto wall_start = std::chrono::steady_clock::now();
  std::size_t k = 0;
  for (const io::StereoImageEntry& frame : images.frames) {
    if (frame.t_ns > t_end) break;
    for (; k < imu.size() && imu[k].t_ns <= frame.t_ns; ++k) pipeline.addImu(imu[k]);
    const cv::Mat left = cv::imread(frame.left_path, cv::IMREAD_GRAYSCALE);
    const cv::Mat right = cv::imread(frame.right_path, cv::IMREAD_GRAYSCALE);
    if (left.empty()) log::warn("{}: cannot read image", frame.left_path);
    pipeline.addStereo(frame.t_ns, left, right);
    progress.update(frame.t_ns);
  }
  for (; k < imu.size() && imu[k].t_ns <= t_end + 100'000'000; ++k) pipeline.addImu(imu[k]);
  pipeline.flush();
  progress.done();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  io::writeTumTrajectory(args.out, trajectory);
  log::info("wrote {} poses to {} ({} frames in {:.1f} s, {} resets)", trajectory.size(), args.out,
            frames.size(), wall_s, resets);
  if (!args.stats.empty()) {
    std::ofstream out(args.stats);
    if (!out) throw Error(args.stats + ": cannot open for writing");
    out << nlohmann::json{{"dataset", args.dataset},
                          {"mode", args.mode},
                          {"wall_time_s", wall_s},
                          {"resets", resets},
                          {"frames", frames}}
               .dump(1)
        << "\n";
  }
  return 0;
}

}  // namespace

Command addRunCommand(CLI::App& root) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* app = root.add_subcommand("run", "Run the estimator on a dataset folder");
  app->add_option("--dataset", args->dataset, "Dataset folder (EuRoC/ASL layout, design 5)")
      ->required();
  app->add_option("--out", args->out, "Output trajectory (TUM: t x y z qx qy qz qw)")->required();
  app->add_option("--mode", args->mode, "vio, vio-leg, walk-vio or leg-inertial")
      ->check(CLI::IsMember({"vio", "vio-leg", "walk-vio", "leg-inertial"}))
      ->capture_default_str();
  app->add_option("--config", args->config,
                  "Estimator configuration: ours (config/estimator.yaml) or a VINS-Fusion file");
  app->add_option("--stats", args->stats, "Write per-frame statistics as JSON");
  app->add_option("--max-seconds", args->max_seconds, "Stop after this many seconds of data");
  return {app, [args] { return runDataset(*args); }};
}

}  // namespace walkvio::apps
