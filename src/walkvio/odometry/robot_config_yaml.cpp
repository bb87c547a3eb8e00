#include "walkvio/odometry/robot_config_yaml.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <filesystem>
#include <vector>

#include "walkvio/core/errors.hpp"
#include "walkvio/io/yaml_reader.hpp"

namespace walkvio::odometry {

using io::YamlNode;

namespace {

constexpr double kUnitTolerance = 1e-6;  // unit quaternion / orthonormal rotation check

/// {rows: 4, cols: 4, data: [16 numbers]} or {translation: [x, y, z], quaternion_wxyz: [w, x, y, z]}.
Se3 readTransform(const YamlNode& node) {
  node.requireMap();
  if (node.has("rows") || node.has("cols") || node.has("data")) {
    node.allowOnly({"rows", "cols", "data"});
    const Eigen::Matrix4d T = node.rowsColsData<4, 4>();
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > kUnitTolerance ||
        R.determinant() < 0.0) {
      node.child("data").fail("the rotation block is not a rotation matrix");
    }
    if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 0.0) {
      node.child("data").fail("the last row must be 0 0 0 1");
    }
    return Se3::fromMatrix(T);
  }
  node.allowOnly({"translation", "quaternion_wxyz"});
  const auto t = node.get<Eigen::Vector3d>("translation");
  const auto q = node.get<Eigen::Vector4d>("quaternion_wxyz");
  const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
  if (std::abs(quat.norm() - 1.0) > kUnitTolerance) {
    node.child("quaternion_wxyz").fail("not a unit quaternion");
  }
  return Se3(quat, t);
}

legs::LegConfig readLeg(const YamlNode& node, const std::string& name) {
  node.requireMap();
  node.allowOnly({"joints", "foot_link"});
  legs::LegConfig leg;
  leg.name = name;
  leg.joints = node.get<std::vector<std::string>>("joints");
  if (leg.joints.size() != 3) node.child("joints").fail("a leg needs 3 joints (HAA, HFE, KFE)");
  leg.foot_link = node.get<std::string>("foot_link");
  return leg;
}

/// An optional number >= 0 into `value`.
void readNonNegative(const YamlNode& root, const std::string& name, double& value) {
  if (root.read(name, value) && !(value >= 0.0)) {
    root.child(name).fail("expected a finite number >= 0");
  }
}

}  // namespace

legs::RobotConfig loadRobotConfig(const std::string& yaml_path) {
  const YamlNode root = YamlNode::loadFile(yaml_path);
  root.requireMap();
  root.allowOnly({"urdf", "base_link", "legs", "joint_order", "T_body_base",
                  "foot_point_in_foot_link", "foot_radius_m", "encoder_noise_rad"});

  legs::RobotConfig config;
  const std::filesystem::path urdf = root.get<std::string>("urdf");
  config.urdf_path = urdf.is_absolute()
                         ? urdf.string()
                         : (std::filesystem::path(yaml_path).parent_path() / urdf).string();
  root.read("base_link", config.base_link);

  const YamlNode legs_node = root.required("legs");
  legs_node.requireMap();
  const std::array<std::string, kNumLegs>& names = legNames();
  legs_node.allowOnly(std::vector<std::string>(names.begin(), names.end()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    config.legs[i] = readLeg(legs_node.required(names[i]), names[i]);
  }

  config.joint_order = root.get<std::vector<std::string>>("joint_order");
  config.T_body_base = readTransform(root.required("T_body_base"));
  root.read("foot_point_in_foot_link", config.foot_point_in_foot_link);
  readNonNegative(root, "foot_radius_m", config.foot_radius_m);
  readNonNegative(root, "encoder_noise_rad", config.encoder_noise_rad);
  return config;
}

std::optional<Se3> readBodyTransform(const std::string& body_yaml, const std::string& key) {
  if (!std::filesystem::exists(body_yaml)) return std::nullopt;
  const YamlNode root = YamlNode::loadFile(body_yaml);
  root.requireMap();
  const YamlNode node = root.child(key);
  if (node.absentOrUnknown("(none)")) return std::nullopt;
  return readTransform(node);
}

}  // namespace walkvio::odometry
