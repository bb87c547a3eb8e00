#pragma once
// Measurement and state records shared by the generator, the readers/writers and the estimator.
// Plain data; frames and units are in the names.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "walkvio/core/se3.hpp"
#include "walkvio/core/time.hpp"

namespace walkvio {

/// Legs in the order LF, RF, LH, RH.
constexpr int kNumLegs = 4;
inline const std::array<std::string, kNumLegs>& legNames() {
  static const std::array<std::string, kNumLegs> kNames{"LF", "RF", "LH", "RH"};
  return kNames;
}

/// One IMU sample in the body (= IMU) frame.
struct ImuSample {
  TimeNs t_ns = 0;
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();  ///< omega_body (angular rate)
  Eigen::Vector3d accel_m_s2 =
      Eigen::Vector3d::Zero();  ///< specific force in body: R_w_b^T (a_w - g_w)
};

/// Joint encoder readings, in the robot config's joint order (12 for a quadruped).
struct JointState {
  TimeNs t_ns = 0;
  Eigen::VectorXd position_rad;
  Eigen::VectorXd velocity_rad_s;  ///< empty when the source has no velocities
};

/// Foot contact flags, LF RF LH RH.
struct ContactState {
  TimeNs t_ns = 0;
  std::array<bool, kNumLegs> in_contact{};
};

/// Ground reaction force at each foot [N], in the body frame, LF RF LH RH.
struct FootForces {
  TimeNs t_ns = 0;
  std::array<Eigen::Vector3d, kNumLegs> force_body_N{};
  bool magnitude_only = false;  ///< only |f| known (stored in force_body_N[l].z())
};

/// A stamped body pose in the world frame.
struct StampedPose {
  TimeNs t_ns = 0;
  Se3 T_world_body;
};

/// Full ground-truth state as in EuRoC's state_groundtruth_estimate0 (17 columns).
struct GroundTruthState {
  TimeNs t_ns = 0;
  Se3 T_world_body;
  Eigen::Vector3d v_world_body = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_m_s2 = Eigen::Vector3d::Zero();
};

}  // namespace walkvio
