#pragma once
// Robot configs for the legs tests, built in code so the kinematics tests do not depend on the
// YAML loader.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <random>
#include <string>

#include "walkvio/legs/robot_config.hpp"

namespace walkvio::testing {

inline std::filesystem::path modelsDir() {
  return std::filesystem::path(WALKVIO_SOURCE_DIR) / "models";
}

/// ANYmal naming (LF_HAA ... RH_KFE, <leg>_FOOT), joint order LF RF LH RH x HAA HFE KFE.
inline legs::RobotConfig anymalConfig(const std::string& urdf,
                                      const Eigen::Vector3d& foot_point = Eigen::Vector3d::Zero()) {
  legs::RobotConfig config;
  config.urdf_path = urdf;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string& name = legNames()[static_cast<std::size_t>(leg)];
    config.legs[static_cast<std::size_t>(leg)] = {
        name, {name + "_HAA", name + "_HFE", name + "_KFE"}, name + "_FOOT"};
    for (const char* j : {"_HAA", "_HFE", "_KFE"}) config.joint_order.push_back(name + j);
  }
  config.foot_point_in_foot_link = foot_point;
  return config;
}

/// Unitree naming (FL_hip_joint, ..., FL_foot), LF=FL RF=FR LH=RL RH=RR, joint order FL FR RL RR;
/// foot point = foot link origin and T_body_base = identity, as in the published FK values.
inline legs::RobotConfig unitreeConfig(const std::string& urdf) {
  legs::RobotConfig config;
  config.urdf_path = urdf;
  const std::array<std::string, kNumLegs> source{"FL", "FR", "RL", "RR"};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string& s = source[static_cast<std::size_t>(leg)];
    config.legs[static_cast<std::size_t>(leg)] = {
        legNames()[static_cast<std::size_t>(leg)],
        {s + "_hip_joint", s + "_thigh_joint", s + "_calf_joint"},
        s + "_foot"};
    for (const char* j : {"_hip_joint", "_thigh_joint", "_calf_joint"}) {
      config.joint_order.push_back(s + j);
    }
  }
  return config;
}

/// A joint vector with entries uniform in [lo, hi].
inline Eigen::VectorXd randomJoints(std::mt19937& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q(i) = u(rng);
  return q;
}

/// q with the leg's three joints (LegConfig order) set to q_leg and the others zero.
inline Eigen::VectorXd legJoints(int num_joints, const std::array<int, 3>& indices,
                                 const Eigen::Vector3d& q_leg) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(num_joints);
  for (int k = 0; k < 3; ++k) q(indices[static_cast<std::size_t>(k)]) = q_leg(k);
  return q;
}

}  // namespace walkvio::testing
