#include "walkvio/ros/bag_reader.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/io/imu_csv.hpp"
#include "walkvio/io/leg_data.hpp"
#include "walkvio/odometry/camera_yaml.hpp"
#include "walkvio/odometry/imu_noise_yaml.hpp"
#include "walkvio/odometry/robot_config_yaml.hpp"
#include "walkvio/ros/messages.hpp"

namespace walkvio::ros {

namespace fs = std::filesystem;

namespace {

constexpr const char* kImage = "sensor_msgs/Image";
constexpr const char* kCompressed = "sensor_msgs/CompressedImage";

std::unique_ptr<rosbag::Bag> openBag(const std::string& path) {
  if (!fs::is_regular_file(path)) throw ParseError(path, "no such bag file");
  auto bag = std::make_unique<rosbag::Bag>();
  try {
    bag->open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw ParseError(path, std::string("not a readable bag (truncated or unindexed?): ") + e.what());
  }
  return bag;
}

std::map<std::string, std::string> topicsOf(const rosbag::Bag& bag) {
  std::map<std::string, std::string> topics;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) topics[c->topic] = c->datatype;
  return topics;
}

std::string listTopics(const std::map<std::string, std::string>& topics) {
  std::string s;
  for (const auto& [topic, type] : topics) s += (s.empty() ? "" : ", ") + topic + " [" + type + "]";
  return s.empty() ? "none" : s;
}

/// Checks that `topic` exists with one of `types`; returns its type.
std::string requireTopic(const std::string& bag, const std::map<std::string, std::string>& topics,
                         const std::string& topic, const std::vector<std::string>& types,
                         const std::string& role) {
  if (topic.empty()) throw ParseError(bag, "no " + role + " topic configured");
  const auto it = topics.find(topic);
  if (it == topics.end()) {
    throw ParseError(bag, "topic " + topic + " (" + role + ") missing; the bag has: " +
                              listTopics(topics));
  }
  if (std::find(types.begin(), types.end(), it->second) == types.end()) {
    std::string expected;
    for (const auto& t : types) expected += (expected.empty() ? "" : " or ") + t;
    throw ParseError(bag, "topic " + topic + " (" + role + ") is " + it->second + ", expected " +
                              expected);
  }
  return it->second;
}

/// Every message of one topic as T, with errors naming bag and topic.
template <typename T, typename F>
void forEach(const rosbag::Bag& bag, const std::string& bag_path, const std::string& topic, F&& f) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  for (const rosbag::MessageInstance& m : view) {
    typename T::ConstPtr msg;
    try {
      msg = m.instantiate<T>();
    } catch (const std::exception& e) {
      throw ParseError(bag_path, "topic " + topic + ": cannot read a message: " + e.what());
    }
    if (!msg) throw ParseError(bag_path, "topic " + topic + ": message of the wrong type");
    try {
      f(*msg);
    } catch (const InvalidArgument& e) {
      throw ParseError(bag_path, "topic " + topic + " at t = " +
                                     std::to_string(toNs(m.getTime())) + " ns: " + e.what());
    }
  }
}

/// Sorts by stamp and drops repeated stamps (a warning names the topic).
template <typename T>
void orderByStamp(std::vector<T>& v, const std::string& bag, const std::string& topic) {
  std::stable_sort(v.begin(), v.end(), [](const T& a, const T& b) { return a.t_ns < b.t_ns; });
  const auto end = std::unique(v.begin(), v.end(), [](const T& a, const T& b) { return a.t_ns == b.t_ns; });
  if (end != v.end()) {
    log::warn("{}: topic {}: {} messages with a repeated stamp dropped", bag, topic,
              static_cast<std::size_t>(v.end() - end));
    v.erase(end, v.end());
  }
}

vision::CameraCalibration cameraFromBagInfo(const rosbag::Bag& bag, const std::string& bag_path,
                                            const RosConfig& cfg, int cam,
                                            const std::map<std::string, std::string>& topics) {
  const std::string name = "cam" + std::to_string(cam);
  const std::string& info_topic = cam == 0 ? cfg.topics.cam0_info : cfg.topics.cam1_info;
  if (info_topic.empty()) {
    throw ConfigError(cfg.path, "calibration",
                      "no " + name + "/sensor.yaml in the calibration folder and no topics." +
                          name + "_info");
  }
  requireTopic(bag_path, topics, info_topic, {"sensor_msgs/CameraInfo"}, name + " info");
  std::optional<vision::CameraIntrinsics> k;
  forEach<sensor_msgs::CameraInfo>(bag, bag_path, info_topic, [&](const sensor_msgs::CameraInfo& m) {
    if (!k) k = intrinsicsFromCameraInfo(m);
  });
  if (!k) throw ParseError(bag_path, "topic " + info_topic + ": no message");
  return cameraFromInfo(cfg, cam, *k);
}

/// The robot config: --robot, else the ros config's `robot`, else leg0/sensor.yaml's robot_model.
std::string robotConfigPath(const RosConfig& cfg, const odometry::SourceOptions& options,
                            const io::LegSensorInfo& sensor) {
  if (!options.robot_config.empty()) return options.robot_config;
  const std::string origin = cfg.calibration_dir.empty()
                                 ? cfg.path
                                 : (fs::path(cfg.calibration_dir) / "leg0" / "sensor.yaml").string();
  if (!cfg.robot.empty()) {
    if (fs::path(cfg.robot).extension() == ".yaml") return cfg.robot;
    return odometry::robotConfigPathFor("", cfg.robot, options.data_dir, cfg.path);
  }
  return odometry::robotConfigPathFor("", sensor.robot_model, options.data_dir, origin);
}

/// The bag and the cam0/cam1 message pairs of its stereo frames, kept open for lazy decoding.
struct FrameStore {
  std::unique_ptr<rosbag::Bag> bag;
  std::vector<std::pair<rosbag::MessageInstance, rosbag::MessageInstance>> frames;
  std::string path;
};

cv::Mat decode(const rosbag::MessageInstance& m, const std::string& bag_path) {
  try {
    if (m.getDataType() == kCompressed) {
      return grayFromCompressedMsg(*m.instantiate<sensor_msgs::CompressedImage>());
    }
    return grayFromImageMsg(*m.instantiate<sensor_msgs::Image>());
  } catch (const InvalidArgument& e) {
    throw ParseError(bag_path, "topic " + m.getTopic() + " at t = " +
                                   std::to_string(toNs(m.getTime())) + " ns: " + e.what());
  } catch (const rosbag::BagException& e) {
    throw ParseError(bag_path, "topic " + m.getTopic() + ": cannot read an image: " + e.what());
  }
}

/// header.stamp of an image message without decoding the pixels twice.
TimeNs imageStamp(const rosbag::MessageInstance& m) {
  if (m.getDataType() == kCompressed) return toNs(m.instantiate<sensor_msgs::CompressedImage>()->header.stamp);
  return toNs(m.instantiate<sensor_msgs::Image>()->header.stamp);
}

}  // namespace

std::map<std::string, std::string> bagTopics(const std::string& bag_path) {
  return topicsOf(*openBag(bag_path));
}

odometry::MeasurementSource calibrationFromConfig(const RosConfig& cfg, const odometry::SourceOptions& options) {
  odometry::MeasurementSource source;
  source.name = cfg.path;
  const fs::path dir(cfg.calibration_dir);
  if (options.cameras && !cfg.calibration_dir.empty() && fs::exists(dir / "cam0" / "sensor.yaml") &&
      fs::exists(dir / "cam1" / "sensor.yaml")) {
    odometry::StereoCalibration rig{odometry::readEurocCameraYaml((dir / "cam0" / "sensor.yaml").string()),
                              odometry::readEurocCameraYaml((dir / "cam1" / "sensor.yaml").string())};
    if (!rig.cam0.T_body_cam) throw ConfigError((dir / "cam0" / "sensor.yaml").string(), "T_BS", "missing");
    if (!rig.cam1.T_body_cam) throw ConfigError((dir / "cam1" / "sensor.yaml").string(), "T_BS", "missing");
    source.cameras = std::move(rig);
  }
  if (!cfg.calibration_dir.empty()) {
    source.imu_noise_origin = (dir / "imu0" / "sensor.yaml").string();
    source.imu_noise = odometry::readEurocImuNoise(source.imu_noise_origin);
  }
  if (options.legs) {
    const io::LegSensorInfo sensor =
        cfg.calibration_dir.empty() ? io::LegSensorInfo{} : io::readLegSensorInfo(cfg.calibration_dir);
    odometry::LegSource legs;
    legs.robot = odometry::loadRobotConfig(robotConfigPath(cfg, options, sensor));
    if (!cfg.calibration_dir.empty()) {
      if (const auto T = odometry::readBodyTransform((dir / "body.yaml").string(), "T_body_base")) {
        legs.robot.T_body_base = *T;
      }
    }
    legs.encoder_noise_rad = sensor.encoder_noise_rad;
    legs.origin = cfg.path;
    source.legs = std::move(legs);
  }
  return source;
}

vision::CameraCalibration cameraFromInfo(const RosConfig& cfg, int cam,
                                         const vision::CameraIntrinsics& intrinsics) {
  const std::string name = "cam" + std::to_string(cam);
  const std::optional<Se3>& T = cam == 0 ? cfg.T_body_cam0 : cfg.T_body_cam1;
  if (!T) throw ConfigError(cfg.path, "T_body_" + name, "missing (needed with " + name + "_info)");
  vision::CameraCalibration c;
  c.name = name;
  c.intrinsics = intrinsics;
  c.T_body_cam = *T;
  return c;
}

namespace {

/// Fills `legs` (robot and calibration already set) with the joint states and the foot forces
/// and/or contacts of the bag; throws ParseError if neither forces nor contacts are there.
odometry::LegSource readLegs(rosbag::Bag& bag, const std::string& bag_path, const RosConfig& cfg,
                             const std::map<std::string, std::string>& topics, odometry::LegSource legs) {
  legs.origin = bag_path + ":" + cfg.topics.joints;
  JointMapper mapper(cfg, legs.robot.joint_order);
  const std::vector<std::string> joint_type{"sensor_msgs/JointState"};
  requireTopic(bag_path, topics, cfg.topics.joints, joint_type, "joint states");
  forEach<sensor_msgs::JointState>(bag, bag_path, cfg.topics.joints,
                                   [&](const sensor_msgs::JointState& m) {
                                     legs.joints.push_back(mapper.joints(m));
                                   });
  orderByStamp(legs.joints, bag_path, cfg.topics.joints);
  const bool has_forces = !cfg.topics.foot_forces.empty() && topics.count(cfg.topics.foot_forces);
  const bool has_contacts = !cfg.topics.contacts.empty() && topics.count(cfg.topics.contacts);
  if (!has_forces && !has_contacts) {
    throw ParseError(bag_path, "neither the foot force topic '" + cfg.topics.foot_forces +
                                   "' nor the contact topic '" + cfg.topics.contacts +
                                   "' is in the bag; the bag has: " + listTopics(topics));
  }
  // One JointState topic into a stamped record list (checked type, stamps in order).
  const auto readJointStateTopic = [&](const std::string& topic, const char* what, auto& out,
                                       auto convert) {
    requireTopic(bag_path, topics, topic, joint_type, what);
    forEach<sensor_msgs::JointState>(bag, bag_path, topic, [&](const sensor_msgs::JointState& m) {
      out.push_back(convert(m));
    });
    orderByStamp(out, bag_path, topic);
  };
  if (has_forces) {
    readJointStateTopic(cfg.topics.foot_forces, "foot forces", legs.forces,
                        [&](const sensor_msgs::JointState& m) { return mapper.forces(m); });
  }
  if (has_contacts) {
    readJointStateTopic(cfg.topics.contacts, "contacts", legs.contacts,
                        [&](const sensor_msgs::JointState& m) { return mapper.contacts(m); });
  }
  if (legs.joints.empty()) throw ParseError(bag_path, "topic " + cfg.topics.joints + ": no messages");
  return legs;
}

/// Pairs the cam0/cam1 images of equal stamps into the source's frame stamps and a lazy
/// load_frame that keeps the bag open; throws ParseError if no pair is found.
void attachFrames(std::unique_ptr<rosbag::Bag> bag, const std::string& bag_path, const RosConfig& cfg,
                  odometry::MeasurementSource& source) {
  auto store = std::make_shared<FrameStore>();
  store->path = bag_path;
  std::map<TimeNs, rosbag::MessageInstance> right;
  std::map<TimeNs, rosbag::MessageInstance> left;
  try {
    rosbag::View r_view(*bag, rosbag::TopicQuery(cfg.topics.cam1));
    for (const rosbag::MessageInstance& m : r_view) right.emplace(imageStamp(m), m);
    rosbag::View l_view(*bag, rosbag::TopicQuery(cfg.topics.cam0));
    for (const rosbag::MessageInstance& m : l_view) left.emplace(imageStamp(m), m);
  } catch (const std::exception& e) {
    throw ParseError(bag_path, "image topics " + cfg.topics.cam0 + ", " + cfg.topics.cam1 +
                                   ": cannot read a message: " + e.what());
  }
  std::size_t unpaired = 0;
  for (const auto& [t, m] : left) {
    const auto it = right.find(t);
    if (it == right.end()) {
      ++unpaired;
      continue;
    }
    source.frame_stamps.push_back(t);
    store->frames.emplace_back(m, it->second);
  }
  unpaired += right.size() - store->frames.size();
  if (unpaired > 0) log::warn("{}: {} images without a partner of the same stamp", bag_path, unpaired);
  source.frames_origin = bag_path + ":" + cfg.topics.cam0;
  if (store->frames.empty()) {
    throw ParseError(bag_path, "topics " + cfg.topics.cam0 + " and " + cfg.topics.cam1 +
                                   ": no stereo pair with equal stamps");
  }
  store->bag = std::move(bag);
  source.load_frame = [store](std::size_t k) {
    const auto& [l, r] = store->frames[k];
    return odometry::StereoPair{decode(l, store->path), decode(r, store->path)};
  };
}

}  // namespace

odometry::MeasurementSource readBag(const std::string& bag_path, const RosConfig& cfg,
                              const odometry::SourceOptions& options) {
  std::unique_ptr<rosbag::Bag> bag = openBag(bag_path);
  const std::map<std::string, std::string> topics = topicsOf(*bag);
  if (options.cameras) {
    requireTopic(bag_path, topics, cfg.topics.cam0, {kImage, kCompressed}, "cam0 images");
    requireTopic(bag_path, topics, cfg.topics.cam1, {kImage, kCompressed}, "cam1 images");
  }
  odometry::MeasurementSource source = calibrationFromConfig(cfg, options);
  source.name = bag_path;
  if (options.cameras && !source.cameras) {
    source.cameras = odometry::StereoCalibration{cameraFromBagInfo(*bag, bag_path, cfg, 0, topics),
                                           cameraFromBagInfo(*bag, bag_path, cfg, 1, topics)};
  }
  requireTopic(bag_path, topics, cfg.topics.imu, {"sensor_msgs/Imu"}, "IMU");
  source.imu_origin = bag_path + ":" + cfg.topics.imu;
  forEach<sensor_msgs::Imu>(*bag, bag_path, cfg.topics.imu,
                            [&](const sensor_msgs::Imu& m) { source.imu.push_back(fromImuMsg(m)); });
  orderByStamp(source.imu, bag_path, cfg.topics.imu);
  if (source.imu.empty()) throw ParseError(bag_path, "topic " + cfg.topics.imu + ": no IMU messages");

  if (options.legs) source.legs = readLegs(*bag, bag_path, cfg, topics, std::move(*source.legs));
  if (options.cameras) attachFrames(std::move(bag), bag_path, cfg, source);
  return source;
}

std::vector<GroundTruthState> readBagGroundTruth(const std::string& bag_path, const RosConfig& cfg) {
  std::vector<GroundTruthState> gt;
  if (cfg.topics.ground_truth.empty()) return gt;
  const std::unique_ptr<rosbag::Bag> bag = openBag(bag_path);
  const auto topics = topicsOf(*bag);
  if (!topics.count(cfg.topics.ground_truth)) return gt;
  requireTopic(bag_path, topics, cfg.topics.ground_truth, {"nav_msgs/Odometry"}, "ground truth");
  forEach<nav_msgs::Odometry>(*bag, bag_path, cfg.topics.ground_truth,
                              [&](const nav_msgs::Odometry& m) { gt.push_back(fromOdometryMsg(m)); });
  orderByStamp(gt, bag_path, cfg.topics.ground_truth);
  return gt;
}

RosConfig rosConfigForBag(const std::string& bag_path, const std::string& explicit_path) {
  if (!explicit_path.empty()) return loadRosConfig(explicit_path);
  const fs::path beside = fs::path(bag_path).replace_extension(".ros.yaml");
  if (fs::exists(beside)) {
    log::info("{}: ros config {}", bag_path, beside.string());
    return loadRosConfig(beside.string());
  }
  log::warn("{}: no --ros-config and no {}; default topics, no calibration", bag_path,
            beside.string());
  return defaultRosConfig();
}

}  // namespace walkvio::ros
