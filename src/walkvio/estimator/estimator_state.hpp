#pragma once
// The estimator's output state of one frame: the body pose T_world_body (world: z up, gravity
// (0, 0, -g)), the body velocity in the world frame and the IMU biases (body frame).

#include <Eigen/Core>

#include "walkvio/core/se3.hpp"
#include "walkvio/core/time.hpp"

namespace walkvio::estimator {

struct EstimatorState {
  TimeNs t_ns = 0;
  Se3 T_world_body;
  Eigen::Vector3d v_world_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
};

}  // namespace walkvio::estimator
