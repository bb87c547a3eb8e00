#include "walkvio/ros/messages.hpp"

#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "walkvio/core/errors.hpp"

namespace walkvio::ros {

TimeNs toNs(const ::ros::Time& t) {
  return static_cast<TimeNs>(t.sec) * 1'000'000'000 + static_cast<TimeNs>(t.nsec);
}

::ros::Time toRosTime(TimeNs t_ns) {
  if (t_ns < 0) throw InvalidArgument("negative stamp " + std::to_string(t_ns) + " ns for ROS");
  ::ros::Time t;
  t.sec = static_cast<std::uint32_t>(t_ns / 1'000'000'000);
  t.nsec = static_cast<std::uint32_t>(t_ns % 1'000'000'000);
  return t;
}

ImuSample fromImuMsg(const sensor_msgs::Imu& msg) {
  ImuSample s;
  s.t_ns = toNs(msg.header.stamp);
  s.gyro_rad_s = {msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z};
  s.accel_m_s2 = {msg.linear_acceleration.x, msg.linear_acceleration.y, msg.linear_acceleration.z};
  return s;
}

sensor_msgs::Imu toImuMsg(const ImuSample& sample, const std::string& frame_id) {
  sensor_msgs::Imu msg;
  msg.header.stamp = toRosTime(sample.t_ns);
  msg.header.frame_id = frame_id;
  msg.orientation_covariance[0] = -1.0;  // no orientation estimate (REP 145)
  msg.angular_velocity.x = sample.gyro_rad_s.x();
  msg.angular_velocity.y = sample.gyro_rad_s.y();
  msg.angular_velocity.z = sample.gyro_rad_s.z();
  msg.linear_acceleration.x = sample.accel_m_s2.x();
  msg.linear_acceleration.y = sample.accel_m_s2.y();
  msg.linear_acceleration.z = sample.accel_m_s2.z();
  return msg;
}

cv::Mat grayFromImageMsg(const sensor_msgs::Image& msg) {
  namespace enc = sensor_msgs::image_encodings;
  const std::string& e = msg.encoding;
  int type = 0;
  if (e == enc::MONO8 || e == enc::TYPE_8UC1) {
    type = CV_8UC1;
  } else if (e == enc::MONO16 || e == enc::TYPE_16UC1) {
    type = CV_16UC1;
  } else if (e == enc::RGB8 || e == enc::BGR8) {
    type = CV_8UC3;
  } else if (e == enc::RGBA8 || e == enc::BGRA8) {
    type = CV_8UC4;
  } else {
    throw InvalidArgument("unsupported image encoding '" + e +
                          "' (mono8, mono16, rgb8, bgr8, rgba8, bgra8)");
  }
  const std::size_t row_bytes = static_cast<std::size_t>(msg.width) * CV_ELEM_SIZE(type);
  if (msg.width == 0 || msg.height == 0 || msg.step < row_bytes ||
      msg.data.size() < static_cast<std::size_t>(msg.step) * msg.height) {
    throw InvalidArgument("image " + std::to_string(msg.width) + "x" + std::to_string(msg.height) +
                          " " + e + ": step " + std::to_string(msg.step) + " and " +
                          std::to_string(msg.data.size()) + " data bytes do not match");
  }
  const cv::Mat view(static_cast<int>(msg.height), static_cast<int>(msg.width), type,
                     const_cast<std::uint8_t*>(msg.data.data()), msg.step);
  cv::Mat gray;
  if (type == CV_8UC1) {
    gray = view.clone();
  } else if (type == CV_16UC1) {
    cv::Mat wide = view.clone();
    if (msg.is_bigendian) {
      for (int r = 0; r < wide.rows; ++r) {
        auto* p = wide.ptr<std::uint16_t>(r);
        for (int c = 0; c < wide.cols; ++c) p[c] = static_cast<std::uint16_t>((p[c] >> 8) | (p[c] << 8));
      }
    }
    wide.convertTo(gray, CV_8UC1, 1.0 / 256.0);
  } else if (e == enc::RGB8) {
    cv::cvtColor(view, gray, cv::COLOR_RGB2GRAY);
  } else if (e == enc::BGR8) {
    cv::cvtColor(view, gray, cv::COLOR_BGR2GRAY);
  } else if (e == enc::RGBA8) {
    cv::cvtColor(view, gray, cv::COLOR_RGBA2GRAY);
  } else {
    cv::cvtColor(view, gray, cv::COLOR_BGRA2GRAY);
  }
  return gray;
}

cv::Mat grayFromCompressedMsg(const sensor_msgs::CompressedImage& msg) {
  if (msg.data.empty()) throw InvalidArgument("empty compressed image (format '" + msg.format + "')");
  const cv::Mat buffer(1, static_cast<int>(msg.data.size()), CV_8UC1,
                       const_cast<std::uint8_t*>(msg.data.data()));
  const cv::Mat gray = cv::imdecode(buffer, cv::IMREAD_GRAYSCALE);
  if (gray.empty()) {
    throw InvalidArgument("cannot decode compressed image (format '" + msg.format + "')");
  }
  return gray;
}

sensor_msgs::Image toImageMsg(const cv::Mat& img, TimeNs t_ns, const std::string& frame_id) {
  namespace enc = sensor_msgs::image_encodings;
  if (img.type() != CV_8UC1 && img.type() != CV_8UC3) {
    throw InvalidArgument("toImageMsg: only 8-bit gray or BGR images");
  }
  sensor_msgs::Image msg;
  msg.header.stamp = toRosTime(t_ns);
  msg.header.frame_id = frame_id;
  msg.height = static_cast<std::uint32_t>(img.rows);
  msg.width = static_cast<std::uint32_t>(img.cols);
  msg.encoding = img.type() == CV_8UC1 ? enc::MONO8 : enc::BGR8;
  msg.is_bigendian = 0;
  msg.step = static_cast<std::uint32_t>(img.cols * img.elemSize());
  msg.data.resize(static_cast<std::size_t>(msg.step) * msg.height);
  for (int r = 0; r < img.rows; ++r) {
    std::memcpy(msg.data.data() + static_cast<std::size_t>(r) * msg.step, img.ptr(r), msg.step);
  }
  return msg;
}

vision::CameraIntrinsics intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& msg) {
  vision::CameraIntrinsics k;
  if (msg.width == 0 || msg.height == 0 || !(msg.K[0] > 0.0) || !(msg.K[4] > 0.0)) {
    throw InvalidArgument("CameraInfo without a size or focal length");
  }
  k.width = static_cast<int>(msg.width);
  k.height = static_cast<int>(msg.height);
  k.fx = msg.K[0];
  k.fy = msg.K[4];
  k.cx = msg.K[2];
  k.cy = msg.K[5];
  const std::vector<double>& d = msg.D;
  const bool all_zero = std::all_of(d.begin(), d.end(), [](double v) { return v == 0.0; });
  if (all_zero) {
    k.model = vision::DistortionModel::kNone;
  } else if (msg.distortion_model == "equidistant" && d.size() >= 4) {
    k.model = vision::DistortionModel::kEquidistant;
  } else if ((msg.distortion_model == "plumb_bob" || msg.distortion_model == "rational_polynomial") &&
             d.size() >= 4 && std::all_of(d.begin() + 4, d.end(), [](double v) { return v == 0.0; })) {
    k.model = vision::DistortionModel::kRadialTangential;
  } else {
    throw InvalidArgument("CameraInfo distortion '" + msg.distortion_model + "' with " +
                          std::to_string(d.size()) +
                          " coefficients is not supported (plumb_bob k1 k2 p1 p2, equidistant)");
  }
  if (k.model != vision::DistortionModel::kNone) {
    for (std::size_t i = 0; i < 4; ++i) k.distortion[i] = d[i];
  }
  return k;
}

sensor_msgs::CameraInfo toCameraInfoMsg(const vision::CameraIntrinsics& k, TimeNs t_ns,
                                        const std::string& frame_id) {
  sensor_msgs::CameraInfo msg;
  msg.header.stamp = toRosTime(t_ns);
  msg.header.frame_id = frame_id;
  msg.width = static_cast<std::uint32_t>(k.width);
  msg.height = static_cast<std::uint32_t>(k.height);
  msg.distortion_model =
      k.model == vision::DistortionModel::kEquidistant ? "equidistant" : "plumb_bob";
  msg.D = {k.distortion[0], k.distortion[1], k.distortion[2], k.distortion[3]};
  if (k.model == vision::DistortionModel::kNone) msg.D = {0.0, 0.0, 0.0, 0.0};
  if (k.model == vision::DistortionModel::kRadialTangential) msg.D.push_back(0.0);
  msg.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  msg.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  msg.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return msg;
}

GroundTruthState fromOdometryMsg(const nav_msgs::Odometry& msg) {
  GroundTruthState s;
  s.t_ns = toNs(msg.header.stamp);
  const auto& p = msg.pose.pose.position;
  const auto& q = msg.pose.pose.orientation;
  s.T_world_body = Se3(Eigen::Quaterniond(q.w, q.x, q.y, q.z), Eigen::Vector3d(p.x, p.y, p.z));
  s.v_world_body = {msg.twist.twist.linear.x, msg.twist.twist.linear.y, msg.twist.twist.linear.z};
  return s;
}

nav_msgs::Odometry toOdometryMsg(TimeNs t_ns, const Se3& T_world_body,
                                 const Eigen::Vector3d& v_world_body,
                                 const std::string& world_frame, const std::string& body_frame) {
  nav_msgs::Odometry msg;
  msg.header.stamp = toRosTime(t_ns);
  msg.header.frame_id = world_frame;
  msg.child_frame_id = body_frame;
  const Eigen::Vector3d& p = T_world_body.translation();
  const Eigen::Quaterniond& q = T_world_body.quaternion();
  msg.pose.pose.position.x = p.x();
  msg.pose.pose.position.y = p.y();
  msg.pose.pose.position.z = p.z();
  msg.pose.pose.orientation.w = q.w();
  msg.pose.pose.orientation.x = q.x();
  msg.pose.pose.orientation.y = q.y();
  msg.pose.pose.orientation.z = q.z();
  msg.twist.twist.linear.x = v_world_body.x();
  msg.twist.twist.linear.y = v_world_body.y();
  msg.twist.twist.linear.z = v_world_body.z();
  return msg;
}

JointMapper::JointMapper(const RosConfig& cfg, std::vector<std::string> joint_order) {
  if (cfg.joint_names.empty()) {
    for (std::string& name : joint_order) joint_refs_.push_back({std::move(name), -1});
  } else {
    if (cfg.joint_names.size() != joint_order.size()) {
      throw ConfigError(cfg.path, "joints.names",
                        std::to_string(cfg.joint_names.size()) + " entries for the robot's " +
                            std::to_string(joint_order.size()) + " joints");
    }
    joint_refs_ = cfg.joint_names;
  }
  const std::size_t per_leg = cfg.foot_forces[0].size();
  for (const auto& leg : cfg.foot_forces) {
    if (leg.size() != per_leg) {
      throw ConfigError(cfg.path, "foot_forces", "every leg needs the same number of entries");
    }
    force_refs_.insert(force_refs_.end(), leg.begin(), leg.end());
  }
  force_3d_ = per_leg == 3;
  contact_refs_.assign(cfg.contacts.begin(), cfg.contacts.end());
}

std::vector<int> JointMapper::resolve(const sensor_msgs::JointState& msg,
                                      const std::vector<EntryRef>& refs, std::size_t array_size,
                                      const char* field) {
  std::vector<int> idx;
  for (const EntryRef& ref : refs) {
    int i = ref.index;
    if (i < 0) {
      const auto it = std::find(msg.name.begin(), msg.name.end(), ref.name);
      if (it == msg.name.end()) {
        throw InvalidArgument("JointState has no entry '" + ref.name + "' (names: " +
                              std::to_string(msg.name.size()) + ")");
      }
      i = static_cast<int>(it - msg.name.begin());
    }
    if (static_cast<std::size_t>(i) >= array_size) {
      throw InvalidArgument(std::string("JointState ") + field + " has " +
                            std::to_string(array_size) + " values, entry " +
                            (ref.name.empty() ? std::to_string(i) : "'" + ref.name + "'") +
                            " is at index " + std::to_string(i));
    }
    idx.push_back(i);
  }
  return idx;
}

JointState JointMapper::joints(const sensor_msgs::JointState& msg) {
  const std::vector<int> idx = resolve(msg, joint_refs_, msg.position.size(), "position");
  JointState j;
  j.t_ns = toNs(msg.header.stamp);
  j.position_rad.resize(static_cast<Eigen::Index>(idx.size()));
  for (std::size_t k = 0; k < idx.size(); ++k) {
    j.position_rad[static_cast<Eigen::Index>(k)] = msg.position[static_cast<std::size_t>(idx[k])];
  }
  if (msg.velocity.size() == msg.position.size()) {
    j.velocity_rad_s.resize(static_cast<Eigen::Index>(idx.size()));
    for (std::size_t k = 0; k < idx.size(); ++k) {
      j.velocity_rad_s[static_cast<Eigen::Index>(k)] = msg.velocity[static_cast<std::size_t>(idx[k])];
    }
  }
  return j;
}

FootForces JointMapper::forces(const sensor_msgs::JointState& msg) {
  const std::vector<int> idx = resolve(msg, force_refs_, msg.effort.size(), "effort");
  FootForces f;
  f.t_ns = toNs(msg.header.stamp);
  f.magnitude_only = !force_3d_;
  for (std::size_t l = 0; l < static_cast<std::size_t>(kNumLegs); ++l) {
    if (force_3d_) {
      for (std::size_t a = 0; a < 3; ++a) {
        f.force_body_N[l][static_cast<Eigen::Index>(a)] = msg.effort[static_cast<std::size_t>(idx[3 * l + a])];
      }
    } else {
      f.force_body_N[l] = Eigen::Vector3d(0.0, 0.0, msg.effort[static_cast<std::size_t>(idx[l])]);
    }
  }
  return f;
}

ContactState JointMapper::contacts(const sensor_msgs::JointState& msg) {
  const std::vector<int> idx = resolve(msg, contact_refs_, msg.position.size(), "position");
  ContactState c;
  c.t_ns = toNs(msg.header.stamp);
  for (std::size_t l = 0; l < static_cast<std::size_t>(kNumLegs); ++l) {
    c.in_contact[l] = msg.position[static_cast<std::size_t>(idx[l])] >= 0.5;
  }
  return c;
}

}  // namespace walkvio::ros
