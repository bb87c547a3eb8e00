#pragma once
// The per-frame state of the sliding window and its parameter blocks:
//   pose       [p_world_body (3), q_world_body (4, x y z w)]   (PoseManifold)
//   speed_bias [v_world_body (3), b_a (3), b_g (3)]             (Euclidean)

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace walkvio::estimator {

constexpr int kSpeedBiasSize = 9;

struct NavState {
  Eigen::Vector3d p_world_body = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_world_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
};

inline NavState navStateFromParameters(const double* pose, const double* speed_bias) {
  NavState s;
  s.p_world_body = Eigen::Map<const Eigen::Vector3d>(pose);
  s.q_world_body = Eigen::Map<const Eigen::Quaterniond>(pose + 3).normalized();
  s.v_world_body = Eigen::Map<const Eigen::Vector3d>(speed_bias);
  s.accel_bias = Eigen::Map<const Eigen::Vector3d>(speed_bias + 3);
  s.gyro_bias = Eigen::Map<const Eigen::Vector3d>(speed_bias + 6);
  return s;
}

}  // namespace walkvio::estimator
