#pragma once
// Conversions between ROS1 messages and walk-vio's records (docs/ros.md).
//
//   sensor_msgs/Imu           <-> ImuSample (angular_velocity = omega_body [rad/s],
//                                 linear_acceleration = specific force in body [m/s^2])
//   sensor_msgs/Image          -> 8-bit gray: mono8 as is, rgb8/bgr8/rgba8/bgra8 to gray,
//                                 mono16 scaled by 1/256 (cv_bridge's convention)
//   sensor_msgs/CompressedImage -> 8-bit gray (cv::imdecode of the PNG/JPEG payload)
//   sensor_msgs/CameraInfo     -> pinhole intrinsics (K, D; plumb_bob/rational_polynomial with
//                                 zero k3.. = radial-tangential, equidistant = equidistant)
//   sensor_msgs/JointState     -> JointState / FootForces / ContactState through the ros
//                                 config's entry mapping (JointMapper)
//   nav_msgs/Odometry         <-> GroundTruthState (pose = T_world_body, twist.linear =
//                                 v_world_body: the world frame, not the child frame)
// Stamps are header.stamp (sec, nsec) <-> int64 ns, exact.

#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "walkvio/core/types.hpp"
#include "walkvio/ros/ros_config.hpp"
#include "walkvio/vision/camera_model.hpp"

namespace walkvio::ros {

/// Throws InvalidArgument for a negative stamp.
TimeNs toNs(const ::ros::Time& t);
::ros::Time toRosTime(TimeNs t_ns);

ImuSample fromImuMsg(const sensor_msgs::Imu& msg);
sensor_msgs::Imu toImuMsg(const ImuSample& sample, const std::string& frame_id);

/// Throws InvalidArgument naming the encoding for an unsupported one or a size mismatch.
cv::Mat grayFromImageMsg(const sensor_msgs::Image& msg);
/// Throws InvalidArgument when the payload cannot be decoded.
cv::Mat grayFromCompressedMsg(const sensor_msgs::CompressedImage& msg);
/// mono8 (8-bit one channel) or bgr8 (8-bit three channels) image message of img.
sensor_msgs::Image toImageMsg(const cv::Mat& img, TimeNs t_ns, const std::string& frame_id);

/// Throws InvalidArgument for a CameraInfo that is not a usable pinhole camera.
vision::CameraIntrinsics intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& msg);
sensor_msgs::CameraInfo toCameraInfoMsg(const vision::CameraIntrinsics& k, TimeNs t_ns,
                                        const std::string& frame_id);

GroundTruthState fromOdometryMsg(const nav_msgs::Odometry& msg);
nav_msgs::Odometry toOdometryMsg(TimeNs t_ns, const Se3& T_world_body,
                                 const Eigen::Vector3d& v_world_body,
                                 const std::string& world_frame, const std::string& body_frame);

/// Picks the robot's joints, the feet's forces and the contact flags out of JointState messages
/// as the ros config says. Name lookups are cached per distinct `name` list.
class JointMapper {
 public:
  /// joint_order: the robot config's joint names.
  JointMapper(const RosConfig& cfg, std::vector<std::string> joint_order);

  /// position (and velocity when every joint has one). Throws InvalidArgument naming the missing
  /// joint or a too short array.
  JointState joints(const sensor_msgs::JointState& msg);
  /// effort entries: 3D forces (body frame) or |f| per foot. Throws as joints().
  FootForces forces(const sensor_msgs::JointState& msg);
  /// position >= 0.5 is contact. Throws as joints().
  ContactState contacts(const sensor_msgs::JointState& msg);

 private:
  std::vector<int> resolve(const sensor_msgs::JointState& msg, const std::vector<EntryRef>& refs,
                           std::size_t array_size, const char* field);
  std::vector<EntryRef> joint_refs_;
  std::vector<EntryRef> force_refs_;  ///< 4 x (3 or 1), flattened
  bool force_3d_ = true;
  std::vector<EntryRef> contact_refs_;
};

}  // namespace walkvio::ros
