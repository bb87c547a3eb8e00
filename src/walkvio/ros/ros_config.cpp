#include "walkvio/ros/ros_config.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <utility>

#include "walkvio/core/errors.hpp"
#include "walkvio/odometry/robot_config_yaml.hpp"

namespace walkvio::ros {

namespace fs = std::filesystem;

namespace {

/// The topics section's keys and the fields they fill (read and written in this order).
constexpr std::pair<const char*, std::string RosTopics::*> kTopicKeys[] = {
    {"cam0", &RosTopics::cam0},           {"cam1", &RosTopics::cam1},
    {"cam0_info", &RosTopics::cam0_info}, {"cam1_info", &RosTopics::cam1_info},
    {"imu", &RosTopics::imu},             {"joints", &RosTopics::joints},
    {"foot_forces", &RosTopics::foot_forces}, {"contacts", &RosTopics::contacts},
    {"ground_truth", &RosTopics::ground_truth}};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(file_, key, what);
  }

  void allowOnly(const YAML::Node& map, const std::string& prefix,
                 const std::set<std::string>& keys) const {
    if (!map.IsMap()) fail(prefix.empty() ? "<root>" : prefix, "expected a map");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (keys.count(key) == 0) fail(prefix.empty() ? key : prefix + "." + key, "unknown key");
    }
  }

  std::string string(const YAML::Node& node, const std::string& key) const {
    if (node.IsNull()) return "";
    if (!node.IsScalar()) fail(key, "expected a string");
    return node.as<std::string>();
  }

  EntryRef entry(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "expected a name or an index");
    EntryRef ref;
    int index = 0;
    if (node.Tag() != "!" && YAML::convert<int>::decode(node, index)) {
      if (index < 0) fail(key, "negative index");
      ref.index = index;
    } else {
      ref.name = node.as<std::string>();
    }
    return ref;
  }

  std::vector<EntryRef> entries(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) fail(key, "expected a list of names or indices");
    std::vector<EntryRef> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      out.push_back(entry(node[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

 private:
  std::string file_;
};

YAML::Node entryNode(const EntryRef& e) {
  return e.index >= 0 ? YAML::Node(e.index) : YAML::Node(e.name);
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
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ParseError(path, "cannot open the file");
  } catch (const YAML::ParserException& e) {
    throw ParseError(path, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
  const Reader r(path);
  RosConfig cfg = defaultRosConfig();
  cfg.path = path;
  if (root.IsNull()) return cfg;
  r.allowOnly(root, "",
              {"topics", "joints", "foot_forces", "contacts", "calibration", "T_body_cam0",
               "T_body_cam1", "robot", "frames"});
  if (const YAML::Node t = root["topics"]) {
    std::set<std::string> topic_keys;
    for (const auto& entry : kTopicKeys) topic_keys.insert(entry.first);
    r.allowOnly(t, "topics", topic_keys);
    for (const auto& [key, field] : kTopicKeys) {
      if (t[key]) cfg.topics.*field = r.string(t[key], std::string("topics.") + key);
    }
  }
  if (const YAML::Node j = root["joints"]) {
    r.allowOnly(j, "joints", {"names"});
    if (j["names"]) cfg.joint_names = r.entries(j["names"], "joints.names");
  }
  for (const char* group : {"foot_forces", "contacts"}) {
    const YAML::Node g = root[group];
    if (!g) continue;
    r.allowOnly(g, group, {"LF", "RF", "LH", "RH"});
    for (int l = 0; l < kNumLegs; ++l) {
      const std::string& leg = legNames()[static_cast<std::size_t>(l)];
      if (!g[leg]) r.fail(std::string(group) + "." + leg, "missing key (all four legs or none)");
      const std::string key = std::string(group) + "." + leg;
      if (std::string(group) == "contacts") {
        cfg.contacts[static_cast<std::size_t>(l)] = r.entry(g[leg], key);
      } else {
        auto e = r.entries(g[leg], key);
        if (e.size() != 1 && e.size() != 3) r.fail(key, "expected [fx, fy, fz] or [f]");
        cfg.foot_forces[static_cast<std::size_t>(l)] = std::move(e);
      }
    }
  }
  const fs::path folder = fs::absolute(fs::path(path)).parent_path();
  if (root["calibration"]) {
    const std::string dir = r.string(root["calibration"], "calibration");
    if (!dir.empty()) {
      cfg.calibration_dir = fs::path(dir).is_absolute() ? dir : (folder / dir).lexically_normal().string();
      if (!fs::is_directory(cfg.calibration_dir)) {
        r.fail("calibration", "no folder " + cfg.calibration_dir);
      }
    }
  }
  cfg.T_body_cam0 = odometry::readBodyTransform(path, "T_body_cam0");
  cfg.T_body_cam1 = odometry::readBodyTransform(path, "T_body_cam1");
  if (root["robot"]) {
    cfg.robot = r.string(root["robot"], "robot");
    if (cfg.robot.find('/') != std::string::npos || fs::path(cfg.robot).extension() == ".yaml") {
      if (fs::path(cfg.robot).is_relative()) cfg.robot = (folder / cfg.robot).lexically_normal().string();
    }
  }
  if (const YAML::Node f = root["frames"]) {
    r.allowOnly(f, "frames", {"world", "body"});
    if (f["world"]) cfg.world_frame = r.string(f["world"], "frames.world");
    if (f["body"]) cfg.body_frame = r.string(f["body"], "frames.body");
    if (cfg.world_frame.empty() || cfg.body_frame.empty()) r.fail("frames", "empty frame id");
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
