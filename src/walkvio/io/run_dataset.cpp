#include "walkvio/io/run_dataset.hpp"

#include <chrono>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/io/camera_yaml.hpp"
#include "walkvio/io/estimator_config.hpp"
#include "walkvio/io/euroc_images.hpp"
#include "walkvio/io/imu_csv.hpp"

namespace walkvio::io {

namespace fs = std::filesystem;

std::string toString(RunMode mode) {
  switch (mode) {
    case RunMode::kVio:
      return "vio";
    case RunMode::kVioLeg:
      return "vio-leg";
    case RunMode::kWalkVio:
      return "walk-vio";
    case RunMode::kLegInertial:
      return "leg-inertial";
  }
  return "unknown";
}

RunMode runModeFromString(const std::string& name) {
  for (const RunMode m : {RunMode::kVio, RunMode::kVioLeg, RunMode::kWalkVio, RunMode::kLegInertial}) {
    if (toString(m) == name) return m;
  }
  throw InvalidArgument("unknown mode '" + name + "' (vio, vio-leg, walk-vio, leg-inertial)");
}

namespace {

fs::path mav0Of(const std::string& dataset) {
  const fs::path d(dataset);
  if (fs::is_directory(d / "mav0")) return d / "mav0";
  if (fs::is_directory(d) && fs::exists(d / "imu0")) return d;
  throw ParseError(dataset, "not a dataset folder (no mav0/ with imu0/ inside)");
}

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

RunOutput runDataset(const RunRequest& request) {
  if (request.mode != RunMode::kVio) {
    throw InvalidArgument("--mode " + toString(request.mode) +
                          ": not available yet (this build implements vio)");
  }
  const fs::path mav0 = mav0Of(request.dataset);
  const vision::CameraCalibration cal0 =
      readEurocCameraYaml((mav0 / "cam0" / "sensor.yaml").string());
  const vision::CameraCalibration cal1 =
      readEurocCameraYaml((mav0 / "cam1" / "sensor.yaml").string());
  if (!cal0.T_body_cam || !cal1.T_body_cam) {
    throw ConfigError((mav0 / "cam0" / "sensor.yaml").string(), "T_BS", "missing");
  }
  estimator::EstimatorOptions options;
  options.T_body_cam0 = *cal0.T_body_cam;
  options.T_body_cam1 = *cal1.T_body_cam;
  options.focal_length_px = cal0.intrinsics.fx;
  if (const auto noise = readEurocImuNoise((mav0 / "imu0" / "sensor.yaml").string())) {
    options.imu_noise = *noise;
  }
  vision::TrackerOptions tracker_options;
  if (!request.config.empty()) {
    const ConfigOverrides overrides = loadEstimatorConfig(request.config, options, tracker_options);
    if (overrides.T_body_cam0 || overrides.T_body_cam1) {
      log::info("{}: camera extrinsics taken from the config, not the dataset", request.config);
    }
  }
  const vision::CameraModel cam0(cal0.intrinsics), cam1(cal1.intrinsics);
  estimator::VioPipeline pipeline(options, tracker_options, cam0, cam1);

  const std::vector<ImuSample> imu = readEurocImu((mav0 / "imu0" / "data.csv").string());
  const StereoImageList images = readEurocStereoImages(mav0.string());
  if (imu.empty()) throw ParseError((mav0 / "imu0" / "data.csv").string(), "no IMU samples");
  if (images.frames.empty()) throw ParseError((mav0 / "cam0").string(), "no stereo images");

  RunOutput output;
  pipeline.setFrameCallback([&output](const estimator::PipelineFrame& f) {
    if (f.result.status == estimator::EstimatorStatus::kReset) ++output.resets;
    if (f.result.state) output.trajectory.push_back({f.result.t_ns, f.result.state->T_world_body});
    output.frames.push_back(f);
  });

  const TimeNs t_start = images.frames.front().t_ns;
  const TimeNs t_end = request.max_seconds > 0 ? t_start + secondsToNs(request.max_seconds)
                                               : images.frames.back().t_ns;
  const auto wall_start = std::chrono::steady_clock::now();
  std::size_t k = 0;
  TimeNs t_last = t_start;
  for (const StereoImageEntry& frame : images.frames) {
    if (frame.t_ns > t_end) break;
    for (; k < imu.size() && imu[k].t_ns <= frame.t_ns; ++k) pipeline.addImu(imu[k]);
    const cv::Mat left = cv::imread(frame.left_path, cv::IMREAD_GRAYSCALE);
    const cv::Mat right = cv::imread(frame.right_path, cv::IMREAD_GRAYSCALE);
    if (left.empty()) log::warn("{}: cannot read image", frame.left_path);
    pipeline.addStereo(frame.t_ns, left, right);
    t_last = frame.t_ns;
    if (request.on_progress) {
      request.on_progress(static_cast<double>(frame.t_ns - t_start) /
                          static_cast<double>(std::max<TimeNs>(1, t_end - t_start)));
    }
  }
  for (; k < imu.size() && imu[k].t_ns <= t_last + 100'000'000; ++k) pipeline.addImu(imu[k]);
  pipeline.flush();
  output.wall_s = msSince(wall_start) / 1e3;
  output.data_s = nsToSeconds(t_last - t_start);
  return output;
}

}  // namespace walkvio::io
