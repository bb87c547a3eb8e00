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
  try {
    bag.open(bag_path, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw Error(bag_path + ": cannot write the bag: " + e.what());
  }
  switch (options.compression) {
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

  std::vector<std::string> joint_names;
  if (source.legs) {
    if (cfg.joint_names.empty()) {
      joint_names = source.legs->robot.joint_order;
    } else {
      for (const EntryRef& e : cfg.joint_names) joint_names.push_back(entryName(e));
    }
  }
  const auto write = [&](const std::string& topic, TimeNs t_ns, const auto& msg) {
    try {
      bag.write(topic, toRosTime(t_ns), msg);
    } catch (const rosbag::BagException& e) {
      throw Error(bag_path + ": cannot write " + topic + ": " + e.what());
    }
  };
  for (const Event& ev : events) {
    switch (ev.stream) {
      case Stream::kImu:
        write(cfg.topics.imu, ev.t_ns, toImuMsg(source.imu[ev.index], "imu"));
        break;
      case Stream::kJoints: {
        const JointState& j = source.legs->joints[ev.index];
        sensor_msgs::JointState msg;
        msg.header.stamp = toRosTime(j.t_ns);
        msg.name = joint_names;
        msg.position.assign(j.position_rad.data(), j.position_rad.data() + j.position_rad.size());
        msg.velocity.assign(j.velocity_rad_s.data(), j.velocity_rad_s.data() + j.velocity_rad_s.size());
        write(cfg.topics.joints, ev.t_ns, msg);
        break;
      }
      case Stream::kForces: {
        const FootForces& f = source.legs->forces[ev.index];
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
        write(cfg.topics.foot_forces, ev.t_ns, msg);
        break;
      }
      case Stream::kContacts: {
        const ContactState& c = source.legs->contacts[ev.index];
        sensor_msgs::JointState msg;
        msg.header.stamp = toRosTime(c.t_ns);
        for (std::size_t l = 0; l < static_cast<std::size_t>(kNumLegs); ++l) {
          msg.name.push_back(entryName(cfg.contacts[l]));
          msg.position.push_back(c.in_contact[l] ? 1.0 : 0.0);
        }
        write(cfg.topics.contacts, ev.t_ns, msg);
        break;
      }
      case Stream::kFrame: {
        const odometry::StereoPair pair = source.load_frame(ev.index);
        const cv::Mat* images[2] = {&pair.first, &pair.second};
        for (int cam = 0; cam < 2; ++cam) {
          const std::string frame = "cam" + std::to_string(cam);
          const std::string& topic = cam == 0 ? cfg.topics.cam0 : cfg.topics.cam1;
          const std::string& info = cam == 0 ? cfg.topics.cam0_info : cfg.topics.cam1_info;
          if (images[cam]->empty()) continue;
          if (options.png_images) {
            write(topic, ev.t_ns, pngMsg(*images[cam], ev.t_ns, frame));
          } else {
            write(topic, ev.t_ns, toImageMsg(*images[cam], ev.t_ns, frame));
          }
          if (!info.empty()) {
            const auto& calib = cam == 0 ? source.cameras->cam0 : source.cameras->cam1;
            write(info, ev.t_ns, toCameraInfoMsg(calib.intrinsics, ev.t_ns, frame));
          }
        }
        break;
      }
      case Stream::kGroundTruth: {
        const GroundTruthState& g = ground_truth[ev.index];
        write(cfg.topics.ground_truth, ev.t_ns,
              toOdometryMsg(g.t_ns, g.T_world_body, g.v_world_body, cfg.world_frame, cfg.body_frame));
        break;
      }
    }
  }
  bag.close();
}

}  // namespace walkvio::ros
