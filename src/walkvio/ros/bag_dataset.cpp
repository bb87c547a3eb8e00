#include "walkvio/ros/bag_dataset.hpp"

#include <filesystem>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/io/trajectory_io.hpp"
#include "walkvio/ros/bag_reader.hpp"
#include "walkvio/ros/bag_writer.hpp"
#include "walkvio/ros/dataset_export.hpp"

namespace walkvio::ros {

namespace fs = std::filesystem;

bool isBagPath(const std::string& path) { return fs::path(path).extension() == ".bag"; }

namespace {

/// How a written ros config names the robot: by model name when the file is the data directory's
/// config/robots/<name>.yaml, else by its path relative to the bag's folder (the folder the ros
/// config is read from), so that the config holds no absolute path.
std::string recordedRobot(const std::string& robot_yaml, const fs::path& bag,
                          const std::string& data_dir) {
  const fs::path file = fs::absolute(robot_yaml).lexically_normal();
  const fs::path robots = (fs::absolute(data_dir) / "config" / "robots").lexically_normal();
  if (file.parent_path() == robots) return file.stem().string();
  return file.lexically_relative(fs::absolute(bag).parent_path()).string();
}

}  // namespace

odometry::RunOutput runBag(const odometry::RunRequest& request, const std::string& ros_config) {
  const RosConfig cfg = rosConfigForBag(request.dataset, ros_config);
  odometry::SourceOptions options;
  options.cameras = request.mode != odometry::RunMode::kLegInertial;
  options.legs = odometry::usesLegs(request.mode);
  options.robot_config = request.robot_config;
  options.data_dir = request.data_dir;
  return odometry::runMeasurements(readBag(request.dataset, cfg, options), request);
}

std::string folderToBag(const std::string& seq_dir, const std::string& bag_path,
                        const FolderToBagOptions& args) {
  const fs::path seq(seq_dir);
  const fs::path mav0 = fs::is_directory(seq / "mav0") ? seq / "mav0" : seq;
  odometry::SourceOptions options;
  options.cameras = fs::exists(mav0 / "cam0" / "data.csv");
  options.legs = fs::is_directory(mav0 / "leg0");
  options.robot_config = args.robot_config;
  options.data_dir = args.data_dir;
  const odometry::MeasurementSource source = odometry::readDatasetFolder(seq_dir, options);
  std::vector<GroundTruthState> gt;
  const fs::path gt_csv = mav0 / "state_groundtruth_estimate0" / "data.csv";
  if (fs::exists(gt_csv)) gt = io::readEurocGroundTruth(gt_csv.string());

  const fs::path bag(bag_path);
  const fs::path calib = fs::path(bag).replace_extension(".calib");
  const fs::path cfg_path = fs::path(bag).replace_extension(".ros.yaml");
  if (!bag.parent_path().empty()) fs::create_directories(bag.parent_path());
  fs::remove_all(calib);
  copyCalibration(mav0.string(), calib.string());
  BagWriteOptions write;
  write.compression = bagCompressionFromString(args.compression);
  write.png_images = args.png_images;
  RosConfig cfg = rosConfigForWrite(source, write, fs::absolute(calib).string());
  if (!args.robot_config.empty()) cfg.robot = recordedRobot(args.robot_config, bag, args.data_dir);
  writeBag(bag_path, source, gt, cfg, write);
  writeRosConfig(cfg_path.string(), cfg);
  log::info("wrote {} ({} IMU samples, {} stereo frames, {} joint states, {} ground-truth poses), "
            "{} and {}/", bag_path, source.imu.size(), source.frame_stamps.size(),
            source.legs ? source.legs->joints.size() : 0, gt.size(), cfg_path.string(),
            calib.string());
  return cfg_path.string();
}

void bagToFolder(const std::string& bag_path, const std::string& seq_dir,
                 const std::string& ros_config, const std::string& robot_config,
                 const std::string& data_dir) {
  const RosConfig cfg = rosConfigForBag(bag_path, ros_config);
  const auto topics = bagTopics(bag_path);
  odometry::SourceOptions options;
  options.cameras = topics.count(cfg.topics.cam0) && topics.count(cfg.topics.cam1);
  options.legs = topics.count(cfg.topics.joints) > 0;
  options.robot_config = robot_config;
  options.data_dir = data_dir;
  const odometry::MeasurementSource source = readBag(bag_path, cfg, options);
  const std::vector<GroundTruthState> gt = readBagGroundTruth(bag_path, cfg);
  writeDatasetFolder(seq_dir, source, gt, cfg.calibration_dir);
  log::info("wrote {} ({} IMU samples, {} stereo frames, {} joint states, {} ground-truth poses)",
            seq_dir, source.imu.size(), source.frame_stamps.size(),
            source.legs ? source.legs->joints.size() : 0, gt.size());
}

}  // namespace walkvio::ros
