#pragma once
// Prior on the IMU biases of one frame, for the first window before any marginalization prior
// exists (the accelerometer bias trades with roll/pitch over short windows without it):
//   r = [ (b_a - b_a0) / sigma_a ; (b_g - b_g0) / sigma_g ]      (6)
// Parameter block: speed_bias [v, b_a, b_g] (9).

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

namespace walkvio::estimator {

class BiasPriorFactor final : public ceres::SizedCostFunction<6, 9> {
 public:
  BiasPriorFactor(const Eigen::Vector3d& accel_bias, const Eigen::Vector3d& gyro_bias,
                  double accel_sigma, double gyro_sigma)
      : accel_bias_(accel_bias),
        gyro_bias_(gyro_bias),
        accel_weight_(1.0 / accel_sigma),
        gyro_weight_(1.0 / gyro_sigma) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::Matrix<double, 9, 1>> sb(parameters[0]);
    Eigen::Map<Eigen::Matrix<double, 6, 1>> r(residuals);
    r.head<3>() = accel_weight_ * (sb.segment<3>(3) - accel_bias_);
    r.tail<3>() = gyro_weight_ * (sb.segment<3>(6) - gyro_bias_);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 6, 9, Eigen::RowMajor>> J(jacobians[0]);
      J.setZero();
      J.block<3, 3>(0, 3) = accel_weight_ * Eigen::Matrix3d::Identity();
      J.block<3, 3>(3, 6) = gyro_weight_ * Eigen::Matrix3d::Identity();
    }
    return true;
  }

 private:
  Eigen::Vector3d accel_bias_;
  Eigen::Vector3d gyro_bias_;
  double accel_weight_;
  double gyro_weight_;
};

}  // namespace walkvio::estimator
