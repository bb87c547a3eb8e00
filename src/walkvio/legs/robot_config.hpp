#pragma once
// Kinematic description of a legged robot for walk-vio: which URDF, which joints form each leg,
// the order of joint vectors, and where the body (= IMU) frame sits. Plain data; io fills it from
// YAML (walkvio::odometry::loadRobotConfig), tests and tools may fill it directly.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "walkvio/core/se3.hpp"
#include "walkvio/core/types.hpp"

namespace walkvio::legs {

/// One leg: its actuated joints from hip to knee and the URDF link at its end.
struct LegConfig {
  std::string name;                 ///< project leg name: LF, RF, LH or RH
  std::vector<std::string> joints;  ///< URDF joint names, hip to knee (3 for HAA, HFE, KFE)
  std::string foot_link;            ///< URDF link whose frame carries the foot point
};

struct RobotConfig {
  std::string urdf_path;                 ///< URDF file, absolute or relative to the working dir
  std::string base_link = "base";        ///< URDF link of the base frame
  std::array<LegConfig, kNumLegs> legs;  ///< in the order LF, RF, LH, RH
  std::vector<std::string> joint_order;  ///< joint names in the order of JointState vectors
  Se3 T_body_base;                       ///< base -> body (= IMU) frame
  Eigen::Vector3d foot_point_in_foot_link = Eigen::Vector3d::Zero();  ///< foot sphere centre [m]
  double foot_radius_m = 0.0;                                         ///< foot sphere radius [m]
  double encoder_noise_rad = 0.0;  ///< joint encoder noise, 1 sigma [rad]
};

}  // namespace walkvio::legs
