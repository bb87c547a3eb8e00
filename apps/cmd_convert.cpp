// walkvio convert: dataset folder <-> rosbag (docs/ros.md); the direction comes from
// which side ends in .bag.
#include <memory>

#include "command.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/ros/bag_dataset.hpp"

namespace walkvio::apps {

namespace {

struct ConvertArgs {
  std::string in;
  std::string out;
  std::string ros_config;
  std::string robot;
  ros::FolderToBagOptions write;
};

int runConvert(const ConvertArgs& a) {
  const bool in_bag = ros::isBagPath(a.in);
  const bool out_bag = ros::isBagPath(a.out);
  if (in_bag == out_bag) {
    throw InvalidArgument("convert: exactly one of --in and --out must be a .bag (got " + a.in +
                          " and " + a.out + ")");
  }
  if (out_bag) {
    ros::FolderToBagOptions write = a.write;
    write.robot_config = a.robot;
    write.data_dir = dataDir().string();
    ros::folderToBag(a.in, a.out, write);
  } else {
    ros::bagToFolder(a.in, a.out, a.ros_config, a.robot, dataDir().string());
  }
  return 0;
}

}  // namespace

Command addConvertCommand(CLI::App& root) {
  auto a = std::make_shared<ConvertArgs>();
  CLI::App* app = root.add_subcommand(
      "convert", "Convert between a dataset folder and a rosbag (direction from the .bag side)");
  app->add_option("--in", a->in, "Dataset folder or .bag")->required();
  app->add_option("--out", a->out,
                  "Output .bag (also writes <stem>.ros.yaml and <stem>.calib/) or folder")
      ->required();
  app->add_option("--ros-config", a->ros_config,
                  "Ros config of an input bag (default: <stem>.ros.yaml beside it)");
  app->add_option("--robot", a->robot, "Robot config YAML (default: leg0/sensor.yaml robot_model)");
  app->add_option("--compression", a->write.compression, "Bag chunk compression: none, bz2, lz4")
      ->check(CLI::IsMember({"none", "bz2", "lz4"}))
      ->capture_default_str();
  app->add_flag("--png-images", a->write.png_images,
                "Images as sensor_msgs/CompressedImage (png) on <topic>/compressed");
  return {app, [a] { return runConvert(*a); }};
}

}  // namespace walkvio::apps
