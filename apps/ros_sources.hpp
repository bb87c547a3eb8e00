#pragma once
// The CLI's bag side (built with WALKVIO_WITH_ROS): `walkvio run` on a .bag, and dataset folders
// written as bags (`walkvio convert`, `walkvio sim --bag`) and back. docs/ros.md.

#include <string>

#include "command.hpp"
#include "walkvio/io/run_dataset.hpp"

namespace walkvio::apps {

/// `walkvio convert` (cmd_convert.cpp).
Command addConvertCommand(CLI::App& root);

/// True for a path ending in .bag.
bool isBagPath(const std::string& path);

/// `walkvio run --dataset X.bag`: the ros config (ros_config, else X.ros.yaml beside the bag).
io::RunOutput runBag(const io::RunRequest& request, const std::string& ros_config);

struct BagWriteArgs {
  std::string compression = "lz4";  ///< none, bz2, lz4
  bool png_images = false;          ///< sensor_msgs/CompressedImage instead of raw mono8
  std::string robot_config;         ///< robot YAML for the joint order; empty: leg0's robot_model
};

/// Folder -> bag: writes bag_path, <stem>.ros.yaml and the calibration folder <stem>.calib/
/// beside it. Returns the ros config path.
std::string folderToBag(const std::string& seq_dir, const std::string& bag_path,
                        const BagWriteArgs& args);

/// Bag -> folder (every stream the bag has; the ros config as for runBag).
void bagToFolder(const std::string& bag_path, const std::string& seq_dir,
                 const std::string& ros_config, const std::string& robot_config);

}  // namespace walkvio::apps
