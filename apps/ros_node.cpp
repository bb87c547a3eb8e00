// walkvio_node: the estimator as a ROS1 node (docs/ros.md). Private parameters:
//   ~ros_config  ros config YAML: topics, JointState mapping, calibration (required)
//   ~config      estimator config YAML (default: the built-in defaults)
//   ~mode        vio, vio-leg or walk-vio (default walk-vio)
//   ~robot       robot config YAML (default: the ros config's `robot` / leg0 robot_model)
//   ~publish_tracking_image  (default true)
#include <glog/logging.h>
#include <ros/ros.h>

#include <cstdlib>
#include <exception>
#include <string>

#include "walkvio/core/log.hpp"
#include "walkvio/ros/vio_node.hpp"

int main(int argc, char** argv) {
  ::ros::init(argc, argv, "walkvio");
  walkvio::log::logToStderr();
  FLAGS_minloglevel = google::GLOG_ERROR;
  ::ros::NodeHandle nh;
  ::ros::NodeHandle pnh("~");
  try {
    walkvio::ros::NodeSettings settings;
    std::string ros_config, mode = "walk-vio";
    if (!pnh.getParam("ros_config", ros_config)) {
      walkvio::log::error("walkvio_node: parameter ~ros_config is required");
      return 1;
    }
    pnh.getParam("config", settings.run.config);
    pnh.getParam("mode", mode);
    pnh.getParam("robot", settings.run.robot_config);
    pnh.param("publish_tracking_image", settings.publish_tracking_image, true);
    const char* data_dir = std::getenv("WALKVIO_DATA_DIR");
    settings.run.data_dir = data_dir ? data_dir : WALKVIO_DATA_DIR_DEFAULT;
    settings.run.mode = walkvio::odometry::runModeFromString(mode);
    settings.ros = walkvio::ros::loadRosConfig(ros_config);
    walkvio::ros::VioNode node(nh, pnh, std::move(settings));
    ::ros::spin();
    walkvio::log::info("walkvio_node: {} frames, {} poses published", node.framesProcessed(),
                       node.posesPublished());
  } catch (const std::exception& e) {
    walkvio::log::error("walkvio_node: {}", e.what());
    return 1;
  }
  return 0;
}
