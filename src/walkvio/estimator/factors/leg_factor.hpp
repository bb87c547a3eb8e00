#pragma once
// Leg kinematic factor between window frames i and j (the paper's r_L).
//
// A foot in ground contact during the whole interval [t_i, t_j] stays put in the world, so its
// body-frame positions s_i = lk(theta_i), s_j = lk(theta_j) satisfy
//   p_w = R_wb_i s_i + p_wb_i = R_wb_j s_j + p_wb_j,  hence
//   r_L = s_j - R_wb_j^T (R_wb_i s_i + p_wb_i - p_wb_j)            (3, body frame j) [m]
// The cost function returns W r_L with a 3x3 weight W = L Gamma: L the square-root information of
// Sigma = Sigma_s_j + (R_j^T R_i) Sigma_s_i (R_j^T R_i)^T + Sigma_slip, and Gamma the walking-motion
// weight (identity or a fixed factor for vio-leg, adaptive_weight.hpp for walk-vio).
//
// Parameter blocks: pose_i (7), pose_j (7), PoseManifold (right-perturbed rotation). Tangent
// Jacobians of r_L, with u = R_i s_i + p_i - p_j and w = R_j^T u:
//   dr/dp_i = -R_j^T       dr/dth_i = R_j^T R_i [s_i]x
//   dr/dp_j =  R_j^T       dr/dth_j = -[w]x

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "walkvio/core/se3.hpp"

namespace walkvio::estimator {

struct LegFootPair {
  Eigen::Vector3d s_i_body = Eigen::Vector3d::Zero();  ///< foot point in body i [m]
  Eigen::Vector3d s_j_body = Eigen::Vector3d::Zero();  ///< foot point in body j [m]
  Eigen::Matrix3d weight = Eigen::Matrix3d::Identity();  ///< W = L Gamma
};

struct LegResidualJacobians {
  Eigen::Matrix<double, 3, 6> pose_i;
  Eigen::Matrix<double, 3, 6> pose_j;
};

/// The unweighted r_L and, if J is not null, its tangent Jacobians.
Eigen::Vector3d legResidual(const LegFootPair& pair, const Se3& T_world_body_i,
                            const Se3& T_world_body_j, LegResidualJacobians* J = nullptr);

/// Sigma of r_L from the foot covariances at both ends (body frames i, j) and an isotropic extra
/// variance [m^2] (foot geometry, slip over the interval).
Eigen::Matrix3d legResidualCovariance(const Eigen::Matrix3d& R_world_body_i,
                                      const Eigen::Matrix3d& R_world_body_j,
                                      const Eigen::Matrix3d& cov_s_i, const Eigen::Matrix3d& cov_s_j,
                                      double extra_variance_m2);

/// L (lower triangular) with L^T L = Sigma^-1; false if Sigma is not symmetric positive definite.
bool squareRootInformation(const Eigen::Matrix3d& sigma, Eigen::Matrix3d* L);

class LegFactor final : public ceres::SizedCostFunction<3, 7, 7> {
 public:
  explicit LegFactor(const LegFootPair& pair) : pair_(pair) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  LegFootPair pair_;
};

}  // namespace walkvio::estimator
