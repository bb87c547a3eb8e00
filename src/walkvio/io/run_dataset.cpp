#include "walkvio/io/run_dataset.hpp"

#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/core/stopwatch.hpp"
#include "walkvio/io/camera_yaml.hpp"
#include "walkvio/io/estimator_config.hpp"
#include "walkvio/io/euroc_images.hpp"
#include "walkvio/io/imu_csv.hpp"
#include "walkvio/io/leg_data.hpp"
#include "walkvio/io/robot_config_yaml.hpp"
#include "walkvio/legs/contact_detector.hpp"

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
  for (const RunMode m :
       {RunMode::kVio, RunMode::kVioLeg, RunMode::kWalkVio, RunMode::kLegInertial}) {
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

/// The robot config: --robot, else config/robots/<leg0 robot_model>.yaml below data_dir.
fs::path robotConfigPath(const RunRequest& request, const LegSensorInfo& sensor,
                         const fs::path& mav0) {
  if (!request.robot_config.empty()) return request.robot_config;
  if (sensor.robot_model.empty()) {
    throw ConfigError((mav0 / "leg0" / "sensor.yaml").string(), "robot_model",
                      "missing: pass the robot config with --robot");
  }
  const std::string model = fs::path(sensor.robot_model).stem().string();
  const fs::path path = fs::path(request.data_dir) / "config" / "robots" / (model + ".yaml");
  if (!fs::exists(path)) {
    throw ConfigError((mav0 / "leg0" / "sensor.yaml").string(), "robot_model",
                      "no robot config " + path.string() + " for '" + sensor.robot_model +
                          "': pass one with --robot");
  }
  return path;
}

/// Legs of a run: kinematics and the time-ordered joint and contact streams.
struct LegInputs {
  std::shared_ptr<const legs::LegKinematics> kinematics;
  std::vector<JointState> joints;
  std::vector<ContactState> contacts;
};

LegInputs readLegInputs(const RunRequest& request, const fs::path& mav0,
                        const legs::ContactOptions& contact_options,
                        estimator::EstimatorOptions& options) {
  // The joint order comes from the robot config, which leg0/sensor.yaml names: read the sensor
  // info first, then the data in the config's joint order.
  const fs::path leg0 = mav0 / "leg0";
  if (!fs::is_directory(leg0)) {
    throw InvalidArgument(mav0.string() + ": mode " + toString(request.mode) +
                          " needs leg data (mav0/leg0/), this dataset has none");
  }
  LegSensorInfo sensor = readLegSensorInfo(mav0.string());
  legs::RobotConfig robot = loadRobotConfig(robotConfigPath(request, sensor, mav0).string());
  if (const auto T = readBodyTransform((mav0 / "body.yaml").string(), "T_body_base")) {
    robot.T_body_base = *T;
  }
  auto data = readLegData(mav0.string(), robot.joint_order);
  if (!data) throw InvalidArgument(mav0.string() + ": no leg0 data");
  options.legs.encoder_noise_rad = data->sensor.encoder_noise_rad && *data->sensor.encoder_noise_rad > 0.0
                                       ? *data->sensor.encoder_noise_rad
                                       : robot.encoder_noise_rad;
  LegInputs inputs;
  inputs.kinematics = std::make_shared<const legs::LegKinematics>(robot);
  inputs.joints = std::move(data->joints);
  if (contact_options.source == legs::ContactSource::kFlags && !data->contacts.empty()) {
    inputs.contacts = std::move(data->contacts);
  } else if (!data->forces.empty()) {
    legs::ContactOptions o = contact_options;
    if (o.source == legs::ContactSource::kFlags) {
      log::info("{}: no contact flags, contact from foot forces", leg0.string());
      o.source = legs::ContactSource::kForce;
    }
    inputs.contacts = legs::detectContacts(data->forces, o);
  } else {
    throw InvalidArgument(leg0.string() + ": neither contacts.csv nor foot_forces.csv");
  }
  if (inputs.joints.empty()) throw ParseError((leg0 / "joint_states.csv").string(), "no rows");
  return inputs;
}

void configureMode(RunMode mode, estimator::EstimatorOptions& options) {
  options.legs.enabled = usesLegs(mode);
  options.legs.adaptive = mode == RunMode::kWalkVio;
  options.use_vision = mode != RunMode::kLegInertial;
}

/// The IMU noise of the dataset unless it is missing or zero (noise-free simulations).
void applyImuNoise(const fs::path& mav0, estimator::EstimatorOptions& options) {
  const auto noise = readEurocImuNoise((mav0 / "imu0" / "sensor.yaml").string());
  if (!noise) return;
  if (!(noise->accel_noise_density > 0.0) || !(noise->gyro_noise_density > 0.0) ||
      !(noise->accel_random_walk > 0.0) || !(noise->gyro_random_walk > 0.0)) {
    log::warn("{}: zero IMU noise densities; using the defaults instead",
              (mav0 / "imu0" / "sensor.yaml").string());
    return;
  }
  options.imu_noise = *noise;
}

}  // namespace

RunOutput runDataset(const RunRequest& request) {
  const fs::path mav0 = mav0Of(request.dataset);
  const bool has_cameras = fs::exists(mav0 / "cam0" / "data.csv");
  const bool use_cameras = has_cameras && request.mode != RunMode::kLegInertial;
  if (!has_cameras && request.mode != RunMode::kLegInertial) {
    throw InvalidArgument(mav0.string() + ": no cameras (mav0/cam0/data.csv); mode " +
                          toString(request.mode) + " needs them (use --mode leg-inertial)");
  }
  estimator::EstimatorOptions options;
  vision::TrackerOptions tracker_options;
  legs::ContactOptions contact_options;
  std::optional<vision::CameraCalibration> cal0, cal1;
  if (use_cameras) {
    cal0 = readEurocCameraYaml((mav0 / "cam0" / "sensor.yaml").string());
    cal1 = readEurocCameraYaml((mav0 / "cam1" / "sensor.yaml").string());
    if (!cal0->T_body_cam) throw ConfigError((mav0 / "cam0" / "sensor.yaml").string(), "T_BS", "missing");
    if (!cal1->T_body_cam) throw ConfigError((mav0 / "cam1" / "sensor.yaml").string(), "T_BS", "missing");
    options.T_body_cam0 = *cal0->T_body_cam;
    options.T_body_cam1 = *cal1->T_body_cam;
    options.focal_length_px = cal0->intrinsics.fx;
  }
  applyImuNoise(mav0, options);
  if (!request.config.empty()) {
    const ConfigOverrides overrides =
        loadEstimatorConfig(request.config, options, tracker_options, &contact_options);
    if (overrides.T_body_cam0 || overrides.T_body_cam1) {
      log::info("{}: camera extrinsics taken from the config, not the dataset", request.config);
    }
  }
  configureMode(request.mode, options);

  const std::vector<ImuSample> imu = readEurocImu((mav0 / "imu0" / "data.csv").string());
  if (imu.empty()) throw ParseError((mav0 / "imu0" / "data.csv").string(), "no IMU samples");
  LegInputs legs_in;
  if (usesLegs(request.mode)) legs_in = readLegInputs(request, mav0, contact_options, options);

  std::unique_ptr<estimator::VioPipeline> pipeline;
  StereoImageList images;
  std::vector<TimeNs> frame_stamps;
  if (use_cameras) {
    images = readEurocStereoImages(mav0.string());
    if (images.frames.empty()) throw ParseError((mav0 / "cam0").string(), "no stereo images");
    for (const auto& f : images.frames) frame_stamps.push_back(f.t_ns);
    pipeline = std::make_unique<estimator::VioPipeline>(
        options, tracker_options, vision::CameraModel(cal0->intrinsics),
        vision::CameraModel(cal1->intrinsics));
  } else {
    // leg-inertial: window frames on a fixed clock over the IMU's time span.
    const TimeNs period = secondsToNs(1.0 / options.legs.frame_rate_hz);
    for (TimeNs t = imu.front().t_ns + period; t <= imu.back().t_ns; t += period) {
      frame_stamps.push_back(t);
    }
    if (frame_stamps.empty()) throw ParseError((mav0 / "imu0" / "data.csv").string(), "too short");
    pipeline = std::make_unique<estimator::VioPipeline>(options);
  }
  if (legs_in.kinematics) pipeline->setLegKinematics(legs_in.kinematics);

  RunOutput output;
  pipeline->setFrameCallback([&output](const estimator::PipelineFrame& f) {
    if (f.result.status == estimator::EstimatorStatus::kReset) ++output.resets;
    if (f.result.state) output.trajectory.push_back({f.result.t_ns, f.result.state->T_world_body});
    output.frames.push_back(f);
  });

  const TimeNs t_start = frame_stamps.front();
  const TimeNs t_end = request.max_seconds > 0 ? t_start + secondsToNs(request.max_seconds)
                                               : frame_stamps.back();
  const Stopwatch wall_time;
  // Merge the streams by stamp; at equal stamps IMU, joints and contacts precede the frame.
  std::size_t k_imu = 0, k_joint = 0, k_contact = 0;
  const auto feedUntil = [&](TimeNs t) {
    constexpr TimeNs kNever = std::numeric_limits<TimeNs>::max();
    for (;;) {
      const TimeNs ti = k_imu < imu.size() ? imu[k_imu].t_ns : kNever;
      const TimeNs tj = k_joint < legs_in.joints.size() ? legs_in.joints[k_joint].t_ns : kNever;
      const TimeNs tc =
          k_contact < legs_in.contacts.size() ? legs_in.contacts[k_contact].t_ns : kNever;
      const TimeNs next = std::min({ti, tj, tc});
      if (next > t) return;
      if (ti == next) {
        pipeline->addImu(imu[k_imu++]);
      } else if (tj == next) {
        pipeline->addJoints(legs_in.joints[k_joint++]);
      } else {
        pipeline->addContact(legs_in.contacts[k_contact++]);
      }
    }
  };
  TimeNs t_last = t_start;
  for (std::size_t f = 0; f < frame_stamps.size() && frame_stamps[f] <= t_end; ++f) {
    const TimeNs t = frame_stamps[f];
    feedUntil(t);
    if (use_cameras) {
      const StereoImageEntry& frame = images.frames[f];
      const cv::Mat left = cv::imread(frame.left_path, cv::IMREAD_GRAYSCALE);
      const cv::Mat right = cv::imread(frame.right_path, cv::IMREAD_GRAYSCALE);
      if (left.empty()) log::warn("{}: cannot read image", frame.left_path);
      pipeline->addStereo(t, left, right);
    } else {
      pipeline->addBlindFrame(t);
    }
    t_last = t;
    if (request.on_progress) {
      request.on_progress(static_cast<double>(t - t_start) /
                          static_cast<double>(std::max<TimeNs>(1, t_end - t_start)));
    }
  }
  feedUntil(t_last + secondsToNs(options.legs.wait_for_data_s) + 100'000'000);
  pipeline->flush();
  output.wall_s = wall_time.elapsedS();
  output.data_s = nsToSeconds(t_last - t_start);
  return output;
}

}  // namespace walkvio::io
