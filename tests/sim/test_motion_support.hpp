#pragma once
// Shared helpers of the motion tests: the project's profiles and the ANYmal C kinematics.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "walkvio/legs/leg_kinematics.hpp"
#include "walkvio/odometry/robot_config_yaml.hpp"
#include "walkvio/sim/motion_profile.hpp"
#include "walkvio/sim/path.hpp"
#include "walkvio/sim/motion_profile_yaml.hpp"

namespace walkvio::sim::testing {

inline std::string sourcePath(const std::string& relative) {
  return std::string(WALKVIO_SOURCE_DIR) + "/" + relative;
}

/// config/sim/motion_<name>.yaml.
inline MotionProfile profile(const std::string& name) {
  return sim::loadMotionProfile(sourcePath("config/sim/motion_" + name + ".yaml"));
}

/// The default path of one shape.
inline PathConfig pathOf(PathShape shape) {
  PathConfig c;
  c.shape = shape;
  return c;
}

inline legs::LegKinematics anymalC() {
  return legs::LegKinematics(odometry::loadRobotConfig(sourcePath("config/robots/anymal_c.yaml")));
}

/// (roll, pitch, yaw) of R = Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R) {
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), std::asin(-R(2, 0)),
                         std::atan2(R(1, 0), R(0, 0)));
}

}  // namespace walkvio::sim::testing
