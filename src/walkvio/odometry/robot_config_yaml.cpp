#include "walkvio/odometry/robot_config_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <filesystem>
#include <set>
#include <utility>
#include <vector>

#include "walkvio/core/errors.hpp"
#include "walkvio/io/yaml_key.hpp"

namespace walkvio::odometry {
namespace {

constexpr double kUnitTolerance = 1e-6;  // unit quaternion / orthonormal rotation check

// Reads typed values from one YAML file, naming the file and the dotted key in every error.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(file_, key, what);
  }

  void requireMap(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) fail(key, "expected a map");
  }

  /// Throws for a key of `map` outside `allowed`.
  void allowOnly(const YAML::Node& map, const std::string& prefix,
                 const std::set<std::string>& allowed) const {
    for (const auto& entry : map) {
      const std::string name = io::yamlKeyName(entry.first, file_, prefix);
      if (allowed.count(name) == 0) fail(join(prefix, name), "unknown key");
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& prefix,
                     const std::string& name) const {
    const YAML::Node node = map[name];
    if (!node) fail(join(prefix, name), "missing key");
    return node;
  }

  std::string string(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "expected a string");
    return node.as<std::string>();
  }

  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "expected a number");
    try {
      return node.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number, got '" + node.as<std::string>() + "'");
    }
  }

  double nonNegative(const YAML::Node& node, const std::string& key) const {
    const double v = number(node, key);
    if (!(v >= 0.0) || !std::isfinite(v)) fail(key, "expected a finite number >= 0");
    return v;
  }

  std::vector<std::string> strings(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) fail(key, "expected a list of names");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      out.push_back(string(node[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key,
                              std::size_t size) const {
    if (!node.IsSequence() || node.size() != size) {
      fail(key, "expected a list of " + std::to_string(size) + " numbers");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < size; ++i) {
      out.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& key) const {
    const std::vector<double> v = numbers(node, key, 3);
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }

  static std::string join(const std::string& prefix, const std::string& name) {
    return prefix.empty() ? name : prefix + "." + name;
  }

 private:
  std::string file_;
};

Se3 readTransform(const Reader& r, const YAML::Node& node, const std::string& key) {
  r.requireMap(node, key);
  if (node["rows"] || node["cols"] || node["data"]) {
    r.allowOnly(node, key, {"rows", "cols", "data"});
    if (r.number(r.require(node, key, "rows"), key + ".rows") != 4.0 ||
        r.number(r.require(node, key, "cols"), key + ".cols") != 4.0) {
      r.fail(key, "rows and cols must be 4");
    }
    const std::vector<double> d = r.numbers(r.require(node, key, "data"), key + ".data", 16);
    Eigen::Matrix4d T;
    for (int i = 0; i < 16; ++i) T(i / 4, i % 4) = d[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > kUnitTolerance ||
        R.determinant() < 0.0) {
      r.fail(key + ".data", "the rotation block is not a rotation matrix");
    }
    if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 0.0) {
      r.fail(key + ".data", "the last row must be 0 0 0 1");
    }
    return Se3::fromMatrix(T);
  }
  r.allowOnly(node, key, {"translation", "quaternion_wxyz"});
  const Eigen::Vector3d t = r.vector3(r.require(node, key, "translation"), key + ".translation");
  const std::vector<double> q =
      r.numbers(r.require(node, key, "quaternion_wxyz"), key + ".quaternion_wxyz", 4);
  const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
  if (std::abs(quat.norm() - 1.0) > kUnitTolerance) {
    r.fail(key + ".quaternion_wxyz", "not a unit quaternion");
  }
  return Se3(quat, t);
}

legs::LegConfig readLeg(const Reader& r, const YAML::Node& node, const std::string& name) {
  const std::string key = "legs." + name;
  r.requireMap(node, key);
  r.allowOnly(node, key, {"joints", "foot_link"});
  legs::LegConfig leg;
  leg.name = name;
  leg.joints = r.strings(r.require(node, key, "joints"), key + ".joints");
  if (leg.joints.size() != 3) r.fail(key + ".joints", "a leg needs 3 joints (HAA, HFE, KFE)");
  leg.foot_link = r.string(r.require(node, key, "foot_link"), key + ".foot_link");
  return leg;
}

YAML::Node loadYaml(const std::string& yaml_path) {
  try {
    return YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    throw ParseError(yaml_path, "cannot open the file");
  } catch (const YAML::ParserException& e) {
    throw ParseError(yaml_path, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
}

}  // namespace

legs::RobotConfig loadRobotConfig(const std::string& yaml_path) {
  const YAML::Node root = loadYaml(yaml_path);
  const Reader r(yaml_path);
  r.requireMap(root, "<root>");
  r.allowOnly(root, "",
              {"urdf", "base_link", "legs", "joint_order", "T_body_base", "foot_point_in_foot_link",
               "foot_radius_m", "encoder_noise_rad"});

  legs::RobotConfig config;
  const std::filesystem::path urdf = r.string(r.require(root, "", "urdf"), "urdf");
  config.urdf_path = urdf.is_absolute()
                         ? urdf.string()
                         : (std::filesystem::path(yaml_path).parent_path() / urdf).string();
  if (root["base_link"]) config.base_link = r.string(root["base_link"], "base_link");

  const YAML::Node legs_node = r.require(root, "", "legs");
  r.requireMap(legs_node, "legs");
  const std::array<std::string, kNumLegs>& names = legNames();
  r.allowOnly(legs_node, "legs", std::set<std::string>(names.begin(), names.end()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    config.legs[i] = readLeg(r, r.require(legs_node, "legs", names[i]), names[i]);
  }

  config.joint_order = r.strings(r.require(root, "", "joint_order"), "joint_order");
  config.T_body_base = readTransform(r, r.require(root, "", "T_body_base"), "T_body_base");
  if (root["foot_point_in_foot_link"]) {
    config.foot_point_in_foot_link =
        r.vector3(root["foot_point_in_foot_link"], "foot_point_in_foot_link");
  }
  if (root["foot_radius_m"]) {
    config.foot_radius_m = r.nonNegative(root["foot_radius_m"], "foot_radius_m");
  }
  if (root["encoder_noise_rad"]) {
    config.encoder_noise_rad = r.nonNegative(root["encoder_noise_rad"], "encoder_noise_rad");
  }
  return config;
}

std::optional<Se3> readBodyTransform(const std::string& body_yaml, const std::string& key) {
  if (!std::filesystem::exists(body_yaml)) return std::nullopt;
  const YAML::Node root = loadYaml(body_yaml);
  const Reader r(body_yaml);
  r.requireMap(root, "<root>");
  if (!root[key]) return std::nullopt;
  return readTransform(r, root[key], key);
}

}  // namespace walkvio::odometry
