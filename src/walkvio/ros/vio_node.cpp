#include "walkvio/ros/vio_node.hpp"

#include <tf2_msgs/TFMessage.h>

#include <limits>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/ros/bag_reader.hpp"
#include "walkvio/vision/debug_draw.hpp"

namespace walkvio::ros {

namespace {

/// Images older than this behind the newest one without a partner are dropped [ns].
constexpr TimeNs kPairTimeoutNs = 500'000'000;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

VioNode::VioNode(::ros::NodeHandle& nh, ::ros::NodeHandle& private_nh, NodeSettings settings)
    : settings_(std::move(settings)) {
  const odometry::RunMode mode = settings_.run.mode;
  const bool cameras = mode != odometry::RunMode::kLegInertial;
  if (!cameras) throw InvalidArgument("walkvio_node: mode leg-inertial is not supported live");
  odometry::SourceOptions options;
  options.cameras = true;
  options.legs = odometry::usesLegs(mode);
  options.robot_config = settings_.run.robot_config;
  options.data_dir = settings_.run.data_dir;
  calibration_ = calibrationFromConfig(settings_.ros, options);
  if (calibration_.legs) {
    mapper_.emplace(settings_.ros, calibration_.legs->robot.joint_order);
  }
  const RosTopics& t = settings_.ros.topics;
  odometry_pub_ = private_nh.advertise<nav_msgs::Odometry>("odometry", 100);
  path_pub_ = private_nh.advertise<nav_msgs::Path>("path", 10);
  imu_odometry_pub_ = private_nh.advertise<nav_msgs::Odometry>("imu_odometry", 400);
  tracking_pub_ = private_nh.advertise<sensor_msgs::Image>("tracking_image", 5);
  tf_pub_ = nh.advertise<tf2_msgs::TFMessage>("/tf", 100);
  path_.header.frame_id = settings_.ros.world_frame;

  subscribeImages(nh, 0, t.cam0);
  subscribeImages(nh, 1, t.cam1);
  subscribers_.push_back(nh.subscribe(t.imu, 4000, &VioNode::onImu, this));
  if (calibration_.legs) {
    subscribers_.push_back(nh.subscribe(t.joints, 4000, &VioNode::onJoints, this));
    if (!t.foot_forces.empty()) subscribers_.push_back(nh.subscribe(t.foot_forces, 4000, &VioNode::onForces, this));
    if (!t.contacts.empty()) subscribers_.push_back(nh.subscribe(t.contacts, 4000, &VioNode::onContacts, this));
  }
  if (calibration_.cameras) {
    start();
  } else {
    for (int cam = 0; cam < 2; ++cam) {
      const std::string& info = cam == 0 ? t.cam0_info : t.cam1_info;
      if (info.empty()) {
        throw ConfigError(settings_.ros.path, "calibration",
                          "no camN/sensor.yaml in the calibration folder and no topics.camN_info");
      }
      subscribers_.push_back(nh.subscribe<sensor_msgs::CameraInfo>(
          info, 2, [this, cam](const sensor_msgs::CameraInfo::ConstPtr& m) { onCameraInfo(cam, m); }));
    }
    log::info("walkvio_node: waiting for {} and {}", t.cam0_info, t.cam1_info);
  }
}

void VioNode::subscribeImages(::ros::NodeHandle& nh, int cam, const std::string& topic) {
  if (endsWith(topic, "/compressed")) {
    subscribers_.push_back(nh.subscribe<sensor_msgs::CompressedImage>(
        topic, 200, [this, cam, topic](const sensor_msgs::CompressedImage::ConstPtr& m) {
          try {
            onImage(cam, toNs(m->header.stamp), grayFromCompressedMsg(*m));
          } catch (const InvalidArgument& e) {
            log::warn("{}: {}", topic, e.what());
          }
        }));
  } else {
    subscribers_.push_back(nh.subscribe<sensor_msgs::Image>(
        topic, 200, [this, cam, topic](const sensor_msgs::Image::ConstPtr& m) {
          try {
            onImage(cam, toNs(m->header.stamp), grayFromImageMsg(*m));
          } catch (const InvalidArgument& e) {
            log::warn("{}: {}", topic, e.what());
          }
        }));
  }
}

void VioNode::onCameraInfo(int cam, const sensor_msgs::CameraInfo::ConstPtr& msg) {
  if (calibration_.cameras || info_[cam]) return;
  info_[cam] = intrinsicsFromCameraInfo(*msg);
  if (info_[0] && info_[1]) {
    calibration_.cameras = odometry::StereoCalibration{cameraFromInfo(settings_.ros, 0, *info_[0]),
                                                 cameraFromInfo(settings_.ros, 1, *info_[1])};
    start();
  }
}

void VioNode::start() {
  config_ = odometry::runConfig(calibration_, settings_.run);
  const estimator::EstimatorOptions& o = config_.estimator;
  tracker_ = std::make_unique<vision::FeatureTracker>(
      config_.tracker, vision::CameraModel(calibration_.cameras->cam0.intrinsics),
      vision::CameraModel(calibration_.cameras->cam1.intrinsics),
      o.T_body_cam0.inverse() * o.T_body_cam1);
  estimator_ = std::make_unique<estimator::Estimator>(o);
  if (calibration_.legs) {
    estimator_->setLegKinematics(std::make_shared<const legs::LegKinematics>(calibration_.legs->robot));
    use_flags_ = config_.contact.source == legs::ContactSource::kFlags &&
                 !settings_.ros.topics.contacts.empty();
    if (!use_flags_) {
      legs::ContactOptions c = config_.contact;
      if (c.source == legs::ContactSource::kFlags) c.source = legs::ContactSource::kForce;
      detector_.emplace(c);
    }
  }
  estimator_->setFrameCallback([this](const estimator::FrameResult& r) { publishFrame(r); });
  estimator_->setImuRateCallback([this](const estimator::EstimatorState& s) { publishImuRate(s); });
  log::info("walkvio_node: running, mode {}", odometry::toString(settings_.run.mode));
}

void VioNode::onImage(int cam, TimeNs t_ns, cv::Mat gray) {
  auto& mine = pending_[cam];
  auto& other = pending_[1 - cam];
  const auto it = other.find(t_ns);
  if (it != other.end()) {
    odometry::StereoPair pair = cam == 0 ? odometry::StereoPair{std::move(gray), std::move(it->second)}
                                   : odometry::StereoPair{std::move(it->second), std::move(gray)};
    other.erase(other.begin(), std::next(it));
    mine.erase(mine.begin(), mine.lower_bound(t_ns));
    if (last_fed_ns_ < t_ns) frames_.emplace_back(t_ns, std::move(pair));
    process();
    return;
  }
  mine.emplace(t_ns, std::move(gray));
  while (!mine.empty() && mine.begin()->first < t_ns - kPairTimeoutNs) mine.erase(mine.begin());
}

void VioNode::onImu(const sensor_msgs::Imu::ConstPtr& msg) {
  const ImuSample s = fromImuMsg(*msg);
  if (s.t_ns <= last_imu_ns_) return;
  last_imu_ns_ = s.t_ns;
  imu_.push_back(s);
  process();
}

void VioNode::onJoints(const sensor_msgs::JointState::ConstPtr& msg) {
  try {
    joints_.push_back(mapper_->joints(*msg));
  } catch (const InvalidArgument& e) {
    log::warn("{}: {}", settings_.ros.topics.joints, e.what());
  }
}

void VioNode::onForces(const sensor_msgs::JointState::ConstPtr& msg) {
  if (!detector_) return;
  try {
    contacts_.push_back(detector_->update(mapper_->forces(*msg)));
  } catch (const InvalidArgument& e) {
    log::warn("{}: {}", settings_.ros.topics.foot_forces, e.what());
  }
}

void VioNode::onContacts(const sensor_msgs::JointState::ConstPtr& msg) {
  if (!use_flags_) return;
  try {
    contacts_.push_back(mapper_->contacts(*msg));
  } catch (const InvalidArgument& e) {
    log::warn("{}: {}", settings_.ros.topics.contacts, e.what());
  }
}

void VioNode::feedUntil(TimeNs t_ns) {
  constexpr TimeNs kNever = std::numeric_limits<TimeNs>::max();
  for (;;) {
    const TimeNs ti = imu_.empty() ? kNever : imu_.front().t_ns;
    const TimeNs tj = joints_.empty() ? kNever : joints_.front().t_ns;
    const TimeNs tc = contacts_.empty() ? kNever : contacts_.front().t_ns;
    const TimeNs next = std::min({ti, tj, tc});
    if (next > t_ns) return;
    if (ti == next) {
      estimator_->addImu(imu_.front());
      imu_.pop_front();
    } else if (tj == next) {
      estimator_->addJoints(joints_.front());
      joints_.pop_front();
    } else {
      estimator_->addContact(contacts_.front());
      contacts_.pop_front();
    }
  }
}

void VioNode::process() {
  if (!estimator_) return;
  while (!frames_.empty() && last_imu_ns_ >= frames_.front().first) {
    auto [t_ns, pair] = std::move(frames_.front());
    frames_.pop_front();
    feedUntil(t_ns);
    const vision::FrameFeatures features = tracker_->track(t_ns, pair.first, pair.second);
    estimator_->addFrame(features);
    last_fed_ns_ = t_ns;
    ++frames_processed_;
    if (settings_.publish_tracking_image && tracking_pub_.getNumSubscribers() > 0) {
      tracking_pub_.publish(toImageMsg(vision::drawTracks(features, pair.first), t_ns, "cam0"));
    }
  }
}

void VioNode::publishFrame(const estimator::FrameResult& result) {
  if (!result.state) return;
  const estimator::EstimatorState& s = *result.state;
  const RosConfig& cfg = settings_.ros;
  const nav_msgs::Odometry odom =
      toOdometryMsg(s.t_ns, s.T_world_body, s.v_world_body, cfg.world_frame, cfg.body_frame);
  odometry_pub_.publish(odom);
  geometry_msgs::PoseStamped pose;
  pose.header = odom.header;
  pose.pose = odom.pose.pose;
  path_.header.stamp = odom.header.stamp;
  path_.poses.push_back(pose);
  path_pub_.publish(path_);
  tf2_msgs::TFMessage tf;
  geometry_msgs::TransformStamped T;
  T.header = odom.header;
  T.child_frame_id = cfg.body_frame;
  T.transform.translation.x = pose.pose.position.x;
  T.transform.translation.y = pose.pose.position.y;
  T.transform.translation.z = pose.pose.position.z;
  T.transform.rotation = pose.pose.orientation;
  tf.transforms.push_back(T);
  tf_pub_.publish(tf);
}

void VioNode::publishImuRate(const estimator::EstimatorState& state) {
  const RosConfig& cfg = settings_.ros;
  imu_odometry_pub_.publish(
      toOdometryMsg(state.t_ns, state.T_world_body, state.v_world_body, cfg.world_frame, cfg.body_frame));
}

}  // namespace walkvio::ros
