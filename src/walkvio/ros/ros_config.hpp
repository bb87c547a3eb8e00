#pragma once
// The ROS side of a run (docs/ros.md): which topics carry what, how a sensor_msgs/JointState maps
// onto the robot's joints, feet and contacts, and where the calibration is. One YAML file, given
// by `--ros-config` (bags) or the node's `~ros_config` parameter:
//
//   topics:
//     cam0: /cam0/image_raw            sensor_msgs/Image or sensor_msgs/CompressedImage
//     cam1: /cam1/image_raw
//     cam0_info: ""                    sensor_msgs/CameraInfo (optional: intrinsics, see below)
//     cam1_info: ""
//     imu: /imu0                       sensor_msgs/Imu
//     joints: /joint_states            sensor_msgs/JointState: position [rad], velocity [rad/s]
//     foot_forces: /foot_forces        sensor_msgs/JointState, forces in `effort` [N] ("": none)
//     contacts: /contacts              sensor_msgs/JointState, flags in `position` ("": none)
//     ground_truth: /ground_truth      nav_msgs/Odometry, T_world_body ("": none)
//   joints:
//     names: [...]        message names of the robot's joints in its joint_order (default: the
//                         joint_order itself); an integer instead of a name is an index
//   foot_forces:          per leg LF RF LH RH: [fx, fy, fz] (3D, body frame) or [f] (|f|) entries
//     LF: [LF_fx, LF_fy, LF_fz]        of the foot_forces message (names or indices)
//   contacts: {LF: LF, RF: RF, LH: LH, RH: RH}   entries of the contacts message (position >= 0.5)
//   calibration: DIR      folder in the dataset layout (cam0/sensor.yaml, cam1/sensor.yaml,
//                         imu0/sensor.yaml, leg0/sensor.yaml, body.yaml), relative to this file
//   T_body_cam0: {...}    extrinsics when DIR has no camN/sensor.yaml (intrinsics then come from
//   T_body_cam1: {...}    camN_info); form as T_body_base in config/robots/*.yaml
//   robot: anymal_c       robot config: a name under config/robots/ or a YAML path (default:
//                         DIR/leg0/sensor.yaml robot_model)
//   frames: {world: world, body: body}   TF / message frame ids of the node
//
// Unknown keys are errors (ConfigError naming the file and key).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "walkvio/core/se3.hpp"
#include "walkvio/core/types.hpp"

namespace walkvio::ros {

struct RosTopics {
  std::string cam0 = "/cam0/image_raw";
  std::string cam1 = "/cam1/image_raw";
  std::string cam0_info;
  std::string cam1_info;
  std::string imu = "/imu0";
  std::string joints = "/joint_states";
  std::string foot_forces = "/foot_forces";
  std::string contacts = "/contacts";
  std::string ground_truth = "/ground_truth";
};

/// An entry of a JointState message: by name, or by index when index >= 0.
struct EntryRef {
  std::string name;
  int index = -1;
};

struct RosConfig {
  std::string path;  ///< the file read ("" for the defaults)
  RosTopics topics;
  std::vector<EntryRef> joint_names;  ///< empty: the robot's joint_order by name
  std::array<std::vector<EntryRef>, kNumLegs> foot_forces;  ///< 3 (fx fy fz) or 1 (|f|) each
  std::array<EntryRef, kNumLegs> contacts;                  ///< default LF RF LH RH
  std::string calibration_dir;  ///< absolute; empty: none
  std::optional<Se3> T_body_cam0;
  std::optional<Se3> T_body_cam1;
  std::string robot;  ///< name or path; empty: the calibration's leg0/sensor.yaml
  std::string world_frame = "world";
  std::string body_frame = "body";
};

/// The defaults above: the topics `walkvio convert` writes, 3D foot forces LF_fx ... RH_fz.
RosConfig defaultRosConfig();

/// Reads a ros config file. Throws ParseError (unreadable, YAML syntax) or ConfigError naming the
/// file and the key.
RosConfig loadRosConfig(const std::string& path);

/// Writes cfg as a ros config file (calibration_dir written relative to the file's folder when
/// it lies below it). Throws Error if the file cannot be written.
void writeRosConfig(const std::string& path, const RosConfig& cfg);

}  // namespace walkvio::ros
