#include "walkvio/odometry/dataset_folder.hpp"

#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/io/euroc_images.hpp"
#include "walkvio/io/imu_csv.hpp"
#include "walkvio/io/leg_data.hpp"
#include "walkvio/odometry/camera_yaml.hpp"
#include "walkvio/odometry/imu_noise_yaml.hpp"
#include "walkvio/odometry/robot_config_yaml.hpp"

namespace walkvio::odometry {

namespace fs = std::filesystem;

namespace {

/// leg0/ of a dataset folder: the robot config its sensor.yaml names, the data in that config's
/// joint order.
LegSource readFolderLegs(const SourceOptions& request, const fs::path& mav0) {
  // The joint order comes from the robot config, which leg0/sensor.yaml names: read the sensor
  // info first, then the data in the config's joint order.
  const fs::path leg0 = mav0 / "leg0";
  if (!fs::is_directory(leg0)) {
    throw InvalidArgument(mav0.string() + ": leg data requested (mav0/leg0/), this dataset has none");
  }
  io::LegSensorInfo sensor = io::readLegSensorInfo(mav0.string());
  LegSource legs;
  legs.robot = loadRobotConfig(robotConfigPathFor(request.robot_config, sensor.robot_model,
                                                  request.data_dir,
                                                  (leg0 / "sensor.yaml").string()));
  if (const auto T = readBodyTransform((mav0 / "body.yaml").string(), "T_body_base")) {
    legs.robot.T_body_base = *T;
  }
  auto data = io::readLegData(mav0.string(), legs.robot.joint_order);
  if (!data) throw InvalidArgument(mav0.string() + ": no leg0 data");
  legs.encoder_noise_rad = data->sensor.encoder_noise_rad;
  legs.joints = std::move(data->joints);
  legs.contacts = std::move(data->contacts);
  legs.forces = std::move(data->forces);
  legs.origin = leg0.string();
  if (legs.contacts.empty() && legs.forces.empty()) {
    throw InvalidArgument(leg0.string() + ": neither contacts.csv nor foot_forces.csv");
  }
  if (legs.joints.empty()) throw ParseError((leg0 / "joint_states.csv").string(), "no rows");
  return legs;
}

}  // namespace

std::string mav0Folder(const std::string& dataset) {
  const fs::path d(dataset);
  if (fs::is_directory(d / "mav0")) return (d / "mav0").string();
  if (fs::is_directory(d) && fs::exists(d / "imu0")) return d.string();
  throw ParseError(dataset, "not a dataset folder (no mav0/ with imu0/ inside)");
}

std::string robotConfigPathFor(const std::string& explicit_path, const std::string& robot_model,
                               const std::string& data_dir, const std::string& origin) {
  if (!explicit_path.empty()) return explicit_path;
  if (robot_model.empty()) {
    throw ConfigError(origin, "robot_model", "missing: pass the robot config with --robot");
  }
  const std::string model = fs::path(robot_model).stem().string();
  const fs::path path = fs::path(data_dir) / "config" / "robots" / (model + ".yaml");
  if (!fs::exists(path)) {
    throw ConfigError(origin, "robot_model",
                      "no robot config " + path.string() + " for '" + robot_model +
                          "': pass one with --robot");
  }
  return path.string();
}

MeasurementSource readDatasetFolder(const std::string& dataset, const SourceOptions& options) {
  const fs::path mav0 = mav0Folder(dataset);
  MeasurementSource source;
  source.name = mav0.string();
  if (options.cameras) {
    if (!fs::exists(mav0 / "cam0" / "data.csv")) {
      throw InvalidArgument(mav0.string() + ": cameras requested, none (mav0/cam0/data.csv)");
    }
    StereoCalibration rig{readEurocCameraYaml((mav0 / "cam0" / "sensor.yaml").string()),
                          readEurocCameraYaml((mav0 / "cam1" / "sensor.yaml").string())};
    if (!rig.cam0.T_body_cam) throw ConfigError((mav0 / "cam0" / "sensor.yaml").string(), "T_BS", "missing");
    if (!rig.cam1.T_body_cam) throw ConfigError((mav0 / "cam1" / "sensor.yaml").string(), "T_BS", "missing");
    source.cameras = std::move(rig);
  }
  source.imu_noise_origin = (mav0 / "imu0" / "sensor.yaml").string();
  source.imu_noise = readEurocImuNoise(source.imu_noise_origin);
  source.imu_origin = (mav0 / "imu0" / "data.csv").string();
  source.imu = io::readEurocImu(source.imu_origin);
  if (source.imu.empty()) throw ParseError(source.imu_origin, "no IMU samples");
  if (options.legs) source.legs = readFolderLegs(options, mav0);
  if (options.cameras) {
    auto images = std::make_shared<const io::StereoImageList>(io::readEurocStereoImages(mav0.string()));
    source.frames_origin = (mav0 / "cam0").string();
    if (images->frames.empty()) throw ParseError(source.frames_origin, "no stereo images");
    for (const auto& f : images->frames) source.frame_stamps.push_back(f.t_ns);
    source.load_frame = [images](std::size_t k) {
      const io::StereoImageEntry& frame = images->frames[k];
      StereoPair pair{cv::imread(frame.left_path, cv::IMREAD_GRAYSCALE),
                      cv::imread(frame.right_path, cv::IMREAD_GRAYSCALE)};
      if (pair.first.empty()) log::warn("{}: cannot read image", frame.left_path);
      if (pair.second.empty() && !frame.right_path.empty()) {
        log::warn("{}: cannot read image (frame used as mono)", frame.right_path);
      }
      return pair;
    };
  }
  return source;
}

}  // namespace walkvio::odometry
