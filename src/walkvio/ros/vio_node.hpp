#pragma once
// walkvio_node: the estimator on live ROS1 topics (docs/ros.md, "The node").
//
// Subscribes (names from the ros config): cam0/cam1 (sensor_msgs/Image, or CompressedImage when
// the topic ends in /compressed), camN_info (only while the calibration folder lacks the
// cameras), imu, joints, foot_forces, contacts. Measurements are buffered and fed in stamp order:
// a stereo frame (equal cam0/cam1 stamps) is processed once IMU samples up to its stamp arrived.
// Publishes in the node's private namespace:
//   ~odometry       nav_msgs/Odometry   T_world_body and v_world_body at each estimated frame
//   ~path           nav_msgs/Path       every estimated pose so far
//   ~imu_odometry   nav_msgs/Odometry   IMU-rate propagation from the newest window state
//   ~tracking_image sensor_msgs/Image   left image with the tracked features (bgr8)
//   /tf             world -> body (frame ids from the ros config)

#include <ros/ros.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/CameraInfo.h>
#include <nav_msgs/Path.h>

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "walkvio/estimator/estimator.hpp"
#include "walkvio/legs/contact_detector.hpp"
#include "walkvio/odometry/run_dataset.hpp"
#include "walkvio/ros/messages.hpp"
#include "walkvio/ros/ros_config.hpp"
#include "walkvio/vision/feature_tracker.hpp"

namespace walkvio::ros {

struct NodeSettings {
  RosConfig ros;
  odometry::RunRequest run;  ///< mode, estimator config, robot config, data dir (dataset unused)
  bool publish_tracking_image = true;
};

class VioNode {
 public:
  /// Throws ConfigError / ParseError for a bad config or calibration.
  VioNode(::ros::NodeHandle& nh, ::ros::NodeHandle& private_nh, NodeSettings settings);

  /// Frames processed and poses published so far.
  std::size_t framesProcessed() const { return frames_processed_; }
  std::size_t posesPublished() const { return path_.poses.size(); }

 private:
  void onImage(int cam, TimeNs t_ns, cv::Mat gray);
  void onImu(const sensor_msgs::Imu::ConstPtr& msg);
  void onJoints(const sensor_msgs::JointState::ConstPtr& msg);
  void onForces(const sensor_msgs::JointState::ConstPtr& msg);
  void onContacts(const sensor_msgs::JointState::ConstPtr& msg);
  void onCameraInfo(int cam, const sensor_msgs::CameraInfo::ConstPtr& msg);
  void subscribeImages(::ros::NodeHandle& nh, int cam, const std::string& topic);
  /// Builds tracker and estimator once the cameras are calibrated.
  void start();
  /// Feeds the buffered measurements up to each ready frame, then the frame.
  void process();
  void feedUntil(TimeNs t_ns);
  void publishFrame(const estimator::FrameResult& result);
  void publishImuRate(const estimator::EstimatorState& state);

  NodeSettings settings_;
  odometry::MeasurementSource calibration_;
  odometry::Config config_;
  std::optional<JointMapper> mapper_;
  std::optional<legs::ContactDetector> detector_;
  bool use_flags_ = false;
  std::unique_ptr<vision::FeatureTracker> tracker_;
  std::unique_ptr<estimator::Estimator> estimator_;
  std::optional<vision::CameraIntrinsics> info_[2];

  std::map<TimeNs, cv::Mat> pending_[2];  ///< images waiting for their partner
  std::deque<std::pair<TimeNs, odometry::StereoPair>> frames_;
  std::deque<ImuSample> imu_;
  std::deque<JointState> joints_;
  std::deque<ContactState> contacts_;
  TimeNs last_imu_ns_ = -1;
  TimeNs last_fed_ns_ = -1;
  std::size_t frames_processed_ = 0;

  std::vector<::ros::Subscriber> subscribers_;
  ::ros::Publisher odometry_pub_, path_pub_, imu_odometry_pub_, tracking_pub_, tf_pub_;
  nav_msgs::Path path_;
};

}  // namespace walkvio::ros
