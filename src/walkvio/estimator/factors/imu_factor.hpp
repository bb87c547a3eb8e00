#pragma once
// IMU preintegration factor between window frames i and j (15-dim residual).
//
// Parameter blocks, in order: pose_i (7), speed_bias_i (9), pose_j (7), speed_bias_j (9)
// (see nav_state.hpp; poses on the PoseManifold). Frames: world (gravity g_w = (0, 0, -9.81)),
// body = IMU. With T = t_j - t_i, db_a = b_a,i - b_a0, db_g = b_g,i - b_g0 (linearization point of
// the preintegration):
//   r_p  = R_i^T (p_j - p_i - v_i T - g_w T^2 / 2) - (dp + J_p_ba db_a + J_p_bg db_g)
//   r_th = Log( (dR Exp(J_R_bg db_g))^T R_i^T R_j )
//   r_v  = R_i^T (v_j - v_i - g_w T) - (dv + J_v_ba db_a + J_v_bg db_g)
//   r_ba = b_a,j - b_a,i,   r_bg = b_g,j - b_g,i
// weighted by the square-root information of the preintegration covariance.

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "walkvio/estimator/factors/nav_state.hpp"
#include "walkvio/imu/preintegration.hpp"

namespace walkvio::estimator {

using Vector15d = Eigen::Matrix<double, 15, 1>;

/// Jacobians of the unweighted residual w.r.t. the tangent of each block.
struct ImuResidualJacobians {
  Eigen::Matrix<double, 15, 6> pose_i;
  Eigen::Matrix<double, 15, 9> speed_bias_i;
  Eigen::Matrix<double, 15, 6> pose_j;
  Eigen::Matrix<double, 15, 9> speed_bias_j;
};

/// The unweighted residual (see the header comment) and, if J is not null, its Jacobians.
Vector15d imuResidual(const imu::Preintegration& preintegration, const Eigen::Vector3d& g_world,
                      const NavState& state_i, const NavState& state_j,
                      ImuResidualJacobians* J = nullptr);

class ImuFactor final : public ceres::SizedCostFunction<15, 7, 9, 7, 9> {
 public:
  /// Keeps a reference: the preintegration must outlive the factor (it lives in the window).
  ImuFactor(const imu::Preintegration& preintegration, const Eigen::Vector3d& g_world);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const imu::Preintegration& preintegration_;
  Eigen::Vector3d g_world_;
  Eigen::Matrix<double, 15, 15> sqrt_information_;
};

}  // namespace walkvio::estimator
