#pragma once
// The sliding window's states as Ceres parameter blocks (fixed addresses for the estimator's
// lifetime): slot i = window frame i, slots 0 .. size-1; the newest frame is slot `newest`.
//   pose[i]       [p_world_body, q_world_body (x y z w)]     7, PoseManifold
//   speed_bias[i] [v_world_body, b_a, b_g]                    9
//   T_body_cam[c] extrinsics of camera c                      7, PoseManifold
//   td            camera-to-IMU time offset [s]               1

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "walkvio/core/se3.hpp"
#include "walkvio/core/time.hpp"
#include "walkvio/estimator/factors/nav_state.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"
#include "walkvio/imu/preintegration.hpp"

namespace walkvio::estimator {

/// Leg kinematics at one window frame, legs LF RF LH RH.
struct FootFrame {
  bool valid = false;  ///< joint data covered the frame's stamp
  std::array<Eigen::Vector3d, 4> s_body{};  ///< foot points in the body frame [m]
  std::array<Eigen::Matrix3d, 4> cov_s{};   ///< their covariances [m^2]
  /// In contact during the whole interval from the previous window frame to this one.
  std::array<bool, 4> contact_since_previous{};
};

struct WindowState {
  explicit WindowState(int window_size)
      : t_ns(static_cast<std::size_t>(window_size + 1), 0),
        pose(static_cast<std::size_t>(window_size + 1)),
        speed_bias(static_cast<std::size_t>(window_size + 1)),
        preintegration(static_cast<std::size_t>(window_size + 1)),
        feet(static_cast<std::size_t>(window_size + 1)),
        mean_pixel_motion(static_cast<std::size_t>(window_size + 1), Eigen::Vector2d::Zero()) {}

  int size() const { return static_cast<int>(pose.size()); }

  NavState nav(int i) const {
    return navStateFromParameters(pose[static_cast<std::size_t>(i)].data(),
                                  speed_bias[static_cast<std::size_t>(i)].data());
  }
  Se3 T_world_body(int i) const {
    return poseFromParameters(pose[static_cast<std::size_t>(i)].data());
  }
  void setNav(int i, const NavState& s) {
    poseToParameters(Se3(s.q_world_body, s.p_world_body), pose[static_cast<std::size_t>(i)].data());
    auto& sb = speed_bias[static_cast<std::size_t>(i)];
    Eigen::Map<Eigen::Vector3d>{sb.data()} = s.v_world_body;
    Eigen::Map<Eigen::Vector3d>{sb.data() + 3} = s.accel_bias;
    Eigen::Map<Eigen::Vector3d>{sb.data() + 6} = s.gyro_bias;
  }
  Se3 T_body_cam_of(int c) const {
    return poseFromParameters(T_body_cam[static_cast<std::size_t>(c)].data());
  }

  std::vector<TimeNs> t_ns;
  std::vector<std::array<double, 7>> pose;
  std::vector<std::array<double, 9>> speed_bias;
  /// preintegration[i]: from frame i-1 to frame i (null for i = 0).
  std::vector<std::unique_ptr<imu::Preintegration>> preintegration;
  std::vector<FootFrame> feet;
  /// d_k of each frame: mean left-image feature motion from the previous tracker frame [px].
  std::vector<Eigen::Vector2d> mean_pixel_motion;
  std::array<std::array<double, 7>, 2> T_body_cam{};
  std::array<double, 1> td{{0.0}};
};

}  // namespace walkvio::estimator
