#include "walkvio/estimator/factors/leg_factor.hpp"

#include <Eigen/Cholesky>

#include "walkvio/core/so3.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"

namespace walkvio::estimator {

Eigen::Vector3d legResidual(const LegFootPair& pair, const Se3& T_w_bi, const Se3& T_w_bj,
                            LegResidualJacobians* J) {
  const Eigen::Matrix3d R_i = T_w_bi.rotation(), R_j = T_w_bj.rotation();
  const Eigen::Vector3d u = R_i * pair.s_i_body + T_w_bi.translation() - T_w_bj.translation();
  const Eigen::Vector3d w = R_j.transpose() * u;
  if (J != nullptr) {
    J->pose_i.leftCols<3>() = -R_j.transpose();
    J->pose_i.rightCols<3>() = R_j.transpose() * R_i * so3::hat(pair.s_i_body);
    J->pose_j.leftCols<3>() = R_j.transpose();
    J->pose_j.rightCols<3>() = -so3::hat(w);
  }
  return pair.s_j_body - w;
}

Eigen::Matrix3d legResidualCovariance(const Eigen::Matrix3d& R_w_bi, const Eigen::Matrix3d& R_w_bj,
                                      const Eigen::Matrix3d& cov_s_i, const Eigen::Matrix3d& cov_s_j,
                                      double extra_variance_m2) {
  const Eigen::Matrix3d R_ji = R_w_bj.transpose() * R_w_bi;
  return cov_s_j + R_ji * cov_s_i * R_ji.transpose() +
         extra_variance_m2 * Eigen::Matrix3d::Identity();
}

bool squareRootInformation(const Eigen::Matrix3d& sigma, Eigen::Matrix3d* L) {
  if (!sigma.allFinite()) return false;
  // Sigma = C C^T (C lower) => Sigma^-1 = C^-T C^-1, so L = C^-1 satisfies L^T L = Sigma^-1;
  // L is lower triangular, which Ceres does not mind.
  const Eigen::LLT<Eigen::Matrix3d> llt(sigma);
  if (llt.info() != Eigen::Success) return false;
  *L = llt.matrixL().solve(Eigen::Matrix3d::Identity());
  return L->allFinite();
}

bool LegFactor::Evaluate(double const* const* parameters, double* residuals,
                         double** jacobians) const {
  const Se3 T_w_bi = poseFromParameters(parameters[0]);
  const Se3 T_w_bj = poseFromParameters(parameters[1]);
  LegResidualJacobians J;
  const bool want = jacobians != nullptr && (jacobians[0] != nullptr || jacobians[1] != nullptr);
  const Eigen::Vector3d r = legResidual(pair_, T_w_bi, T_w_bj, want ? &J : nullptr);
  Eigen::Map<Eigen::Vector3d>{residuals} = pair_.weight * r;
  if (!want) return true;
  if (jacobians[0] != nullptr) {
    const Eigen::Matrix<double, 3, 6> Jw = pair_.weight * J.pose_i;
    liftTangentJacobian<3>(Jw, T_w_bi.quaternion(), jacobians[0]);
  }
  if (jacobians[1] != nullptr) {
    const Eigen::Matrix<double, 3, 6> Jw = pair_.weight * J.pose_j;
    liftTangentJacobian<3>(Jw, T_w_bj.quaternion(), jacobians[1]);
  }
  return true;
}

}  // namespace walkvio::estimator
