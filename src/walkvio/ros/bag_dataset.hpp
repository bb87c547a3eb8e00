#pragma once
// Bags as datasets (docs/ros.md): the run loop on a .bag (`walkvio run`), and dataset folders
// written as bags (`walkvio convert`, `walkvio sim --bag`) and back.

#include <string>

#include "walkvio/odometry/run_dataset.hpp"

namespace walkvio::ros {

/// True for a path ending in .bag.
bool isBagPath(const std::string& path);

/// `walkvio run --dataset X.bag`: the ros config (ros_config, else X.ros.yaml beside the bag).
odometry::RunOutput runBag(const odometry::RunRequest& request, const std::string& ros_config);

struct FolderToBagOptions {
  std::string compression = "lz4";  ///< none, bz2, lz4
  bool png_images = false;          ///< sensor_msgs/CompressedImage instead of raw mono8
  std::string robot_config;         ///< robot YAML for the joint order; empty: leg0's robot_model
  std::string data_dir;             ///< folder holding config/ (robot config lookup)
};

/// Folder -> bag: writes bag_path, <stem>.ros.yaml and the calibration folder <stem>.calib/
/// beside it. Returns the ros config path.
std::string folderToBag(const std::string& seq_dir, const std::string& bag_path,
                        const FolderToBagOptions& options);

/// Bag -> folder (every stream the bag has; the ros config as for runBag).
/// `data_dir` holds config/ (robot config lookup).
void bagToFolder(const std::string& bag_path, const std::string& seq_dir,
                 const std::string& ros_config, const std::string& robot_config,
                 const std::string& data_dir);

}  // namespace walkvio::ros
