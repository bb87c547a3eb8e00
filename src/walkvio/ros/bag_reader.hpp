#pragma once
// A rosbag (format 2.0, uncompressed, bz2 or lz4 chunks) as a measurement source for the run loop
// (odometry::runMeasurements), no roscore needed. The ros config names the topics and the JointState
// mapping; the calibration comes from its calibration folder (dataset layout), camera intrinsics
// from camN_info when that folder has no camN/sensor.yaml (docs/ros.md). Stamps are header stamps;
// stereo frames pair cam0 and cam1 messages of equal stamps. Images are decoded when the run loop
// asks for them.

#include <map>
#include <string>
#include <vector>

#include "walkvio/core/types.hpp"
#include "walkvio/odometry/run_dataset.hpp"
#include "walkvio/ros/ros_config.hpp"
#include "walkvio/vision/camera_model.hpp"

namespace walkvio::ros {

/// topic -> message type of every connection in the bag. Throws ParseError naming the bag for a
/// file that is not a readable bag (missing, truncated, unindexed).
std::map<std::string, std::string> bagTopics(const std::string& bag_path);

/// The calibration part of a source from the ros config alone (no data): the cameras when the
/// calibration folder has camN/sensor.yaml (options.cameras), the IMU noise, and with options.legs
/// the robot config (--robot, else the config's `robot`, else leg0/sensor.yaml's robot_model),
/// body.yaml's T_body_base and leg0's encoder noise.
odometry::MeasurementSource calibrationFromConfig(const RosConfig& cfg, const odometry::SourceOptions& options);

/// Camera intrinsics from a CameraInfo message plus the ros config's T_body_camN, for cameras the
/// calibration folder lacks. Throws ConfigError when T_body_camN is missing.
vision::CameraCalibration cameraFromInfo(const RosConfig& cfg, int cam,
                                         const vision::CameraIntrinsics& intrinsics);

/// Reads the bag. Throws ParseError naming the bag and the topic for a missing topic, a topic of
/// the wrong message type, an undecodable message or an empty stream; ConfigError for missing
/// calibration; InvalidArgument naming the bag and topic for JointState entries the mapping does
/// not find.
odometry::MeasurementSource readBag(const std::string& bag_path, const RosConfig& cfg,
                              const odometry::SourceOptions& options);

/// The ground truth topic (nav_msgs/Odometry); empty when the config names none or the bag lacks it.
std::vector<GroundTruthState> readBagGroundTruth(const std::string& bag_path, const RosConfig& cfg);

/// The ros config of a bag: `explicit_path` if not empty, else <bag without .bag>.ros.yaml when
/// it exists, else defaultRosConfig() (with a warning).
RosConfig rosConfigForBag(const std::string& bag_path, const std::string& explicit_path);

}  // namespace walkvio::ros
