#include "walkvio/ros/bag_writer.hpp"

#include <rosbag/bag.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <tuple>

#include "walkvio/core/errors.hpp"
#include "walkvio/ros/messages.hpp"

namespace walkvio::ros {

namespace {

/// One message to write: its stamp, stream and index in that stream.
enum class Stream { kImu, kJoints, kForces, kContacts, kFrame, kGroundTruth };
struct Event {
  TimeNs t_ns;
  Stream stream;
  std::size_t index;
};

std::string entryName(const EntryRef& e) { return e.name; }

sensor_msgs::CompressedImage pngMsg(const cv::Mat& gray, TimeNs t_ns, const std::string& frame) {
  sensor_msgs::CompressedImage msg;
  msg.header.stamp = toRosTime(t_ns);
  msg.header.frame_id = frame;
  msg.format = "mono8; png compressed ";
  std::vector<std::uint8_t> buffer;
  if (!cv::imencode(".png", gray, buffer, {cv::IMWRITE_PNG_COMPRESSION, 1})) {
    throw Error("cannot encode a png image");
  }
  msg.data = std::move(buffer);
  return msg;
}

/// Opens bag_path for writing with the requested chunk compression.
void openBag(rosbag::Bag& bag, const std::string& bag_path, BagCompression compression) {
  try {
    bag.open(bag_path, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw Error(bag_path + ": cannot write the bag: " + e.what());
  }
  switch (compression) {
    case BagCompression::kNone:
      bag.setCompression(rosbag::compression::Uncompressed);
      break;
    case BagCompression::kBz2:
      bag.setCompression(rosbag::compression::BZ2);
      break;
    case BagCompression::kLz4:
      bag.setCompression(rosbag::compression::LZ4);
      break;
  }
}

/// Every message of every stream, ordered by stamp and, at equal stamps, by stream.
std::vector<Event> sortedEvents(const odometry::MeasurementSource& source,
                                const std::vector<GroundTruthState>& ground_truth) {
  std::vector<Event> events;
  for (std::size_t k = 0; k < source.imu.size(); ++k) events.push_back({source.imu[k].t_ns, Stream::kImu, k});
  if (source.legs) {
    const odometry::LegSource& legs = *source.legs;
    for (std::size_t k = 0; k < legs.joints.size(); ++k) events.push_back({legs.joints[k].t_ns, Stream::kJoints, k});
    for (std::size_t k = 0; k < legs.forces.size(); ++k) events.push_back({legs.forces[k].t_ns, Stream::kForces, k});
    for (std::size_t k = 0; k < legs.contacts.size(); ++k) events.push_back({legs.contacts[k].t_ns, Stream::kContacts, k});
  }
  if (source.cameras) {
    for (std::size_t k = 0; k < source.frame_stamps.size(); ++k) events.push_back({source.frame_stamps[k], Stream::kFrame, k});
  }
  for (std::size_t k = 0; k < ground_truth.size(); ++k) events.push_back({ground_truth[k].t_ns, Stream::kGroundTruth, k});
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return std::tie(a.t_ns, a.stream) < std::tie(b.t_ns, b.stream);
  });
  return events;
}

/// The JointState names: the config's entries, else the robot's joint order (none without legs).
std::vector<std::string> jointNamesFor(const odometry::MeasurementSource& source, const RosConfig& cfg) {
  std::vector<std::string> joint_names;
  if (source.legs) {
    if (cfg.joint_names.empty()) {
      joint_names = source.legs->robot.joint_order;
    } else {
      for (const EntryRef& e : cfg.joint_names) joint_names.push_back(entryName(e));
    }
  }
  return joint_names;
}

/// Joint angles and velocities as a JointState.
sensor_msgs::JointState jointsMsg(const JointState& j, const std::vector<std::string>& joint_names) {
  sensor_msgs::JointState msg;
  msg.header.stamp = toRosTime(j.t_ns);
  msg.name = joint_names;
  msg.position.assign(j.position_rad.data(), j.position_rad.data() + j.position_rad.size());
  msg.velocity.assign(j.velocity_rad_s.data(), j.velocity_rad_s.data() + j.velocity_rad_s.size());
  return msg;
}

/// Foot forces as JointState efforts, one per configured entry (3 axes or |f| per leg).
sensor_msgs::JointState forcesMsg(const FootForces& f, const RosConfig& cfg) {
  sensor_msgs::JointState msg;
  msg.header.stamp = toRosTime(f.t_ns);
  for (std::size_t l = 0; l < static_cast<std::size_t>(kNumLegs); ++l) {
    const auto& refs = cfg.foot_forces[l];
    for (std::size_t a = 0; a < refs.size(); ++a) {
      msg.name.push_back(entryName(refs[a]));
      msg.effort.push_back(refs.size() == 3 ? f.force_body_N[l][static_cast<Eigen::Index>(a)]
                                            : f.force_body_N[l].z());
    }
  }
  return msg;
}

/// Contact flags as JointState positions (1 in contact, 0 in swing).
sensor_msgs::JointState contactsMsg(const ContactState& c, const RosConfig& cfg) {
  sensor_msgs::JointState msg;
  msg.header.stamp = toRosTime(c.t_ns);
  for (std::size_t l = 0; l < static_cast<std::size_t>(kNumLegs); ++l) {
    msg.name.push_back(entryName(cfg.contacts[l]));
    msg.position.push_back(c.in_contact[l] ? 1.0 : 0.0);
  }
  return msg;
}

/// Writes one message with its stamp as the bag time; throws Error naming the bag and topic.
template <typename Msg>
void writeMsg(rosbag::Bag& bag, const std::string& bag_path, const std::string& topic, TimeNs t_ns,
              const Msg& msg) {
  try {
    bag.write(topic, toRosTime(t_ns), msg);
  } catch (const rosbag::BagException& e) {
    throw Error(bag_path + ": cannot write " + topic + ": " + e.what());
  }
}

/// Writes stereo frame `index`: each non-empty image (raw or png) and its CameraInfo if configured.
void writeFrame(rosbag::Bag& bag, const std::string& bag_path, const odometry::MeasurementSource& source,
                const RosConfig& cfg, const BagWriteOptions& options, std::size_t index, TimeNs t_ns) {
  const odometry::StereoPair pair = source.load_frame(index);
  const cv::Mat* images[2] = {&pair.first, &pair.second};
  for (int cam = 0; cam < 2; ++cam) {
    const std::string frame = "cam" + std::to_string(cam);
    const std::string& topic = cam == 0 ? cfg.topics.cam0 : cfg.topics.cam1;
    const std::string& info = cam == 0 ? cfg.topics.cam0_info : cfg.topics.cam1_info;
    if (images[cam]->empty()) continue;
    if (options.png_images) {
      writeMsg(bag, bag_path, topic, t_ns, pngMsg(*images[cam], t_ns, frame));
    } else {
      writeMsg(bag, bag_path, topic, t_ns, toImageMsg(*images[cam], t_ns, frame));
    }
    if (!info.empty()) {
      const auto& calib = cam == 0 ? source.cameras->cam0 : source.cameras->cam1;
      writeMsg(bag, bag_path, info, t_ns, toCameraInfoMsg(calib.intrinsics, t_ns, frame));
    }
  }
}

}  // namespace


BagCompression bagCompressionFromString(const std::string& name) {
  if (name == "none") return BagCompression::kNone;
  if (name == "bz2") return BagCompression::kBz2;
  if (name == "lz4") return BagCompression::kLz4;
  throw InvalidArgument("unknown bag compression '" + name + "' (none, bz2, lz4)");
}

RosConfig rosConfigForWrite(const odometry::MeasurementSource& source, const BagWriteOptions& options,
                            const std::string& calibration_dir) {
  RosConfig cfg = defaultRosConfig();
  if (options.png_images) {
    cfg.topics.cam0 += "/compressed";
    cfg.topics.cam1 += "/compressed";
  }
  cfg.topics.cam0_info = "/cam0/camera_info";
  cfg.topics.cam1_info = "/cam1/camera_info";
  if (source.legs && !source.legs->forces.empty() && source.legs->forces.front().magnitude_only) {
    for (int l = 0; l < kNumLegs; ++l) {
      cfg.foot_forces[static_cast<std::size_t>(l)] = {{legNames()[static_cast<std::size_t>(l)] + "_f", -1}};
    }
  }
  cfg.calibration_dir = calibration_dir;
  return cfg;
}

void writeBag(const std::string& bag_path, const odometry::MeasurementSource& source,
              const std::vector<GroundTruthState>& ground_truth, const RosConfig& cfg,
              const BagWriteOptions& options) {
  rosbag::Bag bag;
  openBag(bag, bag_path, options.compression);
  const std::vector<Event> events = sortedEvents(source, ground_truth);
  const std::vector<std::string> joint_names = jointNamesFor(source, cfg);
  for (const Event& ev : events) {
    switch (ev.stream) {
      case Stream::kImu:
        writeMsg(bag, bag_path, cfg.topics.imu, ev.t_ns, toImuMsg(source.imu[ev.index], "imu"));
        break;
      case Stream::kJoints:
        writeMsg(bag, bag_path, cfg.topics.joints, ev.t_ns, jointsMsg(source.legs->joints[ev.index], joint_names));
        break;
      case Stream::kForces:
        writeMsg(bag, bag_path, cfg.topics.foot_forces, ev.t_ns, forcesMsg(source.legs->forces[ev.index], cfg));
        break;
      case Stream::kContacts:
        writeMsg(bag, bag_path, cfg.topics.contacts, ev.t_ns, contactsMsg(source.legs->contacts[ev.index], cfg));
        break;
      case Stream::kFrame:
        writeFrame(bag, bag_path, source, cfg, options, ev.index, ev.t_ns);
        break;
      case Stream::kGroundTruth: {
        const GroundTruthState& g = ground_truth[ev.index];
        writeMsg(bag, bag_path, cfg.topics.ground_truth, ev.t_ns,
                 toOdometryMsg(g.t_ns, g.T_world_body, g.v_world_body, cfg.world_frame, cfg.body_frame));
        break;
      }
    }
  }
  bag.close();
}

}  // namespace walkvio::ros
