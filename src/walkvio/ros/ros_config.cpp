#include "walkvio/ros/ros_config.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <utility>

#include "walkvio/core/errors.hpp"
#include "walkvio/io/yaml_reader.hpp"
#include "walkvio/odometry/robot_config_yaml.hpp"

namespace walkvio::ros {

namespace fs = std::filesystem;

using io::YamlNode;

namespace {

/// The topics section's keys and the fields they fill (read and written in this order).
constexpr std::pair<const char*, std::string RosTopics::*> kTopicKeys[] = {
    {"cam0", &RosTopics::cam0},           {"cam1", &RosTopics::cam1},
    {"cam0_info", &RosTopics::cam0_info}, {"cam1_info", &RosTopics::cam1_info},
    {"imu", &RosTopics::imu},             {"joints", &RosTopics::joints},
    {"foot_forces", &RosTopics::foot_forces}, {"contacts", &RosTopics::contacts},
    {"ground_truth", &RosTopics::ground_truth}};

/// A topic, frame or folder name; null (`~`) is the empty name.
std::string name(const YamlNode& node) {
  return node.isNull() ? "" : node.as<std::string>();
}

/// A name or a non-negative index; a quoted number ("0") is a name.
EntryRef entry(const YamlNode& node) {
  if (!node.isScalar()) node.fail("expected a name or an index");
  EntryRef ref;
  int index = 0;
  if (node.yaml().Tag() != "!" && YAML::convert<int>::decode(node.yaml(), index)) {
    if (index < 0) node.fail("negative index");
    ref.index = index;
  } else {
    ref.name = node.as<std::string>();
  }
  return ref;
}

std::vector<EntryRef> entries(const YamlNode& node) {
  node.requireSequence("expected a list of names or indices");
  std::vector<EntryRef> out;
  for (const YamlNode& e : node.elements()) out.push_back(entry(e));
  return out;
}

/// `node` must be a map with only `keys`.
void allowOnly(const YamlNode& node, const std::vector<std::string>& keys) {
  node.requireMap();
  node.allowOnly(keys);
}

YAML::Node entryNode(const EntryRef& e) {
  return e.index >= 0 ? YAML::Node(e.index) : YAML::Node(e.name);
}

/// The topics section: only known keys, each one replacing its default topic.
void readTopics(const YamlNode& root, RosTopics& topics) {
  const YamlNode t = root.child("topics");
  if (!t.present()) return;
  std::vector<std::string> topic_keys;
  for (const auto& entry : kTopicKeys) topic_keys.emplace_back(entry.first);
  allowOnly(t, topic_keys);
  for (const auto& [key, field] : kTopicKeys) {
    if (t.has(key)) topics.*field = name(t.child(key));
  }
}

/// The foot_forces and contacts sections: all four legs or none, [fx, fy, fz] or [f] per leg.
void readLegEntries(const YamlNode& root, RosConfig& cfg) {
  for (const char* group : {"foot_forces", "contacts"}) {
    const YamlNode g = root.child(group);
    if (!g.present()) continue;
    allowOnly(g, {"LF", "RF", "LH", "RH"});
    for (int l = 0; l < kNumLegs; ++l) {
      const std::string& leg = legNames()[static_cast<std::size_t>(l)];
      if (!g.has(leg)) g.failKey(leg, "missing key (all four legs or none)");
      const YamlNode value = g.child(leg);
      if (std::string(group) == "contacts") {
        cfg.contacts[static_cast<std::size_t>(l)] = entry(value);
      } else {
        auto e = entries(value);
        if (e.size() != 1 && e.size() != 3) value.fail("expected [fx, fy, fz] or [f]");
        cfg.foot_forces[static_cast<std::size_t>(l)] = std::move(e);
      }
    }
  }
}

/// The calibration folder, relative to the config's folder unless absolute; it must exist.
void readCalibrationDir(const YamlNode& root, const fs::path& folder, RosConfig& cfg) {
  if (!root.has("calibration")) return;
  const std::string dir = name(root.child("calibration"));
  if (dir.empty()) return;
  cfg.calibration_dir = fs::path(dir).is_absolute() ? dir : (folder / dir).lexically_normal().string();
  if (!fs::is_directory(cfg.calibration_dir)) {
    root.child("calibration").fail("no folder " + cfg.calibration_dir);
  }
}

}  // namespace

RosConfig defaultRosConfig() {
  RosConfig cfg;
  const char* axes[3] = {"fx", "fy", "fz"};
  for (int l = 0; l < kNumLegs; ++l) {
    const std::string& leg = legNames()[static_cast<std::size_t>(l)];
    for (const char* axis : axes) cfg.foot_forces[static_cast<std::size_t>(l)].push_back({leg + "_" + axis, -1});
    cfg.contacts[static_cast<std::size_t>(l)] = {leg, -1};
  }
  return cfg;
}

RosConfig loadRosConfig(const std::string& path) {
  const YamlNode root = io::YamlNode::loadFile(path);
  RosConfig cfg = defaultRosConfig();
  cfg.path = path;
  if (root.isNull()) return cfg;
  allowOnly(root, {"topics", "joints", "foot_forces", "contacts", "calibration", "T_body_cam0",
                   "T_body_cam1", "robot", "frames"});
  readTopics(root, cfg.topics);
  if (const YamlNode j = root.child("joints"); j.present()) {
    allowOnly(j, {"names"});
    if (j.has("names")) cfg.joint_names = entries(j.child("names"));
  }
  readLegEntries(root, cfg);
  const fs::path folder = fs::absolute(fs::path(path)).parent_path();
  readCalibrationDir(root, folder, cfg);
  cfg.T_body_cam0 = odometry::readBodyTransform(path, "T_body_cam0");
  cfg.T_body_cam1 = odometry::readBodyTransform(path, "T_body_cam1");
  if (root.has("robot")) {
    cfg.robot = name(root.child("robot"));
    if (cfg.robot.find('/') != std::string::npos || fs::path(cfg.robot).extension() == ".yaml") {
      if (fs::path(cfg.robot).is_relative()) cfg.robot = (folder / cfg.robot).lexically_normal().string();
    }
  }
  if (const YamlNode f = root.child("frames"); f.present()) {
    allowOnly(f, {"world", "body"});
    if (f.has("world")) cfg.world_frame = name(f.child("world"));
    if (f.has("body")) cfg.body_frame = name(f.child("body"));
    if (cfg.world_frame.empty() || cfg.body_frame.empty()) f.fail("empty frame id");
  }
  return cfg;
}

void writeRosConfig(const std::string& path, const RosConfig& cfg) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "topics" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, field] : kTopicKeys) {
    out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << cfg.topics.*field;
  }
  out << YAML::EndMap;
  if (!cfg.joint_names.empty()) {
    out << YAML::Key << "joints" << YAML::Value << YAML::BeginMap << YAML::Key << "names"
        << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const EntryRef& e : cfg.joint_names) out << entryNode(e);
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::Key << "foot_forces" << YAML::Value << YAML::BeginMap;
  for (int l = 0; l < kNumLegs; ++l) {
    out << YAML::Key << legNames()[static_cast<std::size_t>(l)] << YAML::Value << YAML::Flow
        << YAML::BeginSeq;
    for (const EntryRef& e : cfg.foot_forces[static_cast<std::size_t>(l)]) out << entryNode(e);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  out << YAML::Key << "contacts" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (int l = 0; l < kNumLegs; ++l) {
    out << YAML::Key << legNames()[static_cast<std::size_t>(l)] << YAML::Value
        << entryNode(cfg.contacts[static_cast<std::size_t>(l)]);
  }
  out << YAML::EndMap;
  if (!cfg.calibration_dir.empty()) {
    const fs::path folder = fs::absolute(fs::path(path)).parent_path();
    const fs::path rel = fs::path(cfg.calibration_dir).lexically_relative(folder);
    const bool below = !rel.empty() && rel.begin()->string() != "..";
    out << YAML::Key << "calibration" << YAML::Value
        << (below ? rel.string() : fs::absolute(cfg.calibration_dir).string());
  }
  if (!cfg.robot.empty()) out << YAML::Key << "robot" << YAML::Value << cfg.robot;
  out << YAML::Key << "frames" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "world" << YAML::Value << cfg.world_frame << YAML::Key << "body" << YAML::Value
      << cfg.body_frame << YAML::EndMap;
  out << YAML::EndMap;
  std::ofstream file(path);
  if (!file) throw Error(path + ": cannot open for writing");
  file << "# walk-vio ros config (docs/ros.md), written by walkvio\n" << out.c_str() << "\n";
  if (!file) throw Error(path + ": write failed");
}

}  // namespace walkvio::ros
