#pragma once
// A measurement source (+ ground truth) written as a rosbag with the topics of a ros config
// (docs/ros.md): sensor_msgs/Imu, stereo sensor_msgs/Image (mono8) or CompressedImage (png),
// sensor_msgs/CameraInfo per frame, sensor_msgs/JointState for joints, foot forces (`effort`) and
// contact flags (`position`), nav_msgs/Odometry ground truth. Messages are written in stamp order
// with the header stamp as the bag time, so `rosbag play` replays them at their sensor times.

#include <string>
#include <vector>

#include "walkvio/core/types.hpp"
#include "walkvio/odometry/run_dataset.hpp"
#include "walkvio/ros/ros_config.hpp"

namespace walkvio::ros {

enum class BagCompression { kNone, kBz2, kLz4 };
/// "none", "bz2", "lz4"; throws InvalidArgument otherwise.
BagCompression bagCompressionFromString(const std::string& name);

struct BagWriteOptions {
  BagCompression compression = BagCompression::kLz4;
  bool png_images = false;  ///< sensor_msgs/CompressedImage (png) instead of raw mono8
};

/// The ros config matching what writeBag writes for `source`: the default topics (image topics
/// ending in /compressed with png_images), foot force entries for 3D or |f| forces, the given
/// calibration folder.
RosConfig rosConfigForWrite(const odometry::MeasurementSource& source, const BagWriteOptions& options,
                            const std::string& calibration_dir);

/// Writes the bag (replacing the file). cfg names the topics and the JointState entries (those of
/// rosConfigForWrite). Throws Error naming the bag if it cannot be written.
void writeBag(const std::string& bag_path, const odometry::MeasurementSource& source,
              const std::vector<GroundTruthState>& ground_truth, const RosConfig& cfg,
              const BagWriteOptions& options);

}  // namespace walkvio::ros
