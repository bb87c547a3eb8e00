#include "walkvio/estimator/factors/reprojection_factor.hpp"

#include "walkvio/core/so3.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"

namespace walkvio::estimator {

bool reprojectionResidual(const FeatureObservationPair& obs, const Se3& T_w_bi, const Se3& T_w_bj,
                          const Se3& T_b_ca, const Se3& T_b_co, double lambda, double td,
                          Eigen::Vector2d* r, ReprojectionJacobians* J) {
  using so3::hat;
  if (!(lambda > 0.0)) return false;
  Eigen::Vector3d x_i = obs.x_i;
  Eigen::Vector3d x_j = obs.x_j;
  x_i.head<2>() -= (td - obs.td_i_s) * obs.velocity_i;
  x_j.head<2>() -= (td - obs.td_j_s) * obs.velocity_j;

  const Eigen::Matrix3d R_w_bi = T_w_bi.rotation(), R_w_bj = T_w_bj.rotation();
  const Eigen::Matrix3d R_b_ca = T_b_ca.rotation(), R_b_co = T_b_co.rotation();
  const Eigen::Vector3d P_a = x_i / lambda;
  const Eigen::Vector3d P_bi = R_b_ca * P_a + T_b_ca.translation();
  const Eigen::Vector3d P_w = R_w_bi * P_bi + T_w_bi.translation();
  const Eigen::Vector3d P_bj = R_w_bj.transpose() * (P_w - T_w_bj.translation());
  const Eigen::Vector3d P_o = R_b_co.transpose() * (P_bj - T_b_co.translation());
  if (!(P_o.z() > 1e-9)) return false;

  *r = obs.sqrt_information * (P_o.head<2>() / P_o.z() - x_j.head<2>());
  if (J == nullptr) return true;

  // d(x/z, y/z)/dP, weighted.
  Eigen::Matrix<double, 2, 3> D;
  const double iz = 1.0 / P_o.z();
  D << iz, 0.0, -P_o.x() * iz * iz, 0.0, iz, -P_o.y() * iz * iz;
  D = obs.sqrt_information * D;

  const Eigen::Matrix3d R_o_b = R_b_co.transpose();
  const Eigen::Matrix3d R_bj_w = R_w_bj.transpose();
  const Eigen::Matrix3d R_o_bi = R_o_b * R_bj_w * R_w_bi;  // camera o of j <- body i

  // Pose i: P_w = R_w_bi Exp(dth) P_bi + p_i + dp.
  J->pose_i.leftCols<3>() = D * R_o_b * R_bj_w;
  J->pose_i.rightCols<3>() = D * (-R_o_bi * hat(P_bi));
  // Pose j: P_bj = Exp(-dth) R_bj_w (P_w - p_j - dp).
  J->pose_j.leftCols<3>() = D * (-R_o_b * R_bj_w);
  J->pose_j.rightCols<3>() = D * R_o_b * hat(P_bj);
  const Eigen::Matrix<double, 2, 3> D_R_o_ca = D * (R_o_bi * R_b_ca);  // d r / d P_a
  if (J->want_cameras) {
    // Anchor camera: P_bi = R_b_ca Exp(dth) P_a + t_b_ca + dt.
    J->cam_a.leftCols<3>() = D * R_o_bi;
    J->cam_a.rightCols<3>() = -D_R_o_ca * hat(P_a);
    // Observing camera: P_o = Exp(-dth) R_o_b (P_bj - t_b_co - dt).
    J->cam_o.leftCols<3>() = D * (-R_o_b);
    J->cam_o.rightCols<3>() = D * hat(P_o);
  }
  // Inverse depth: dP_a/dlambda = -x_i / lambda^2.
  J->inverse_depth = D_R_o_ca * (-x_i / (lambda * lambda));
  if (J->want_td) {
    // Time offset: dx_i/dtd = -vel_i (through P_a), dx_j/dtd = -vel_j (enters r with a minus).
    const Eigen::Vector3d dxi_dtd(-obs.velocity_i.x(), -obs.velocity_i.y(), 0.0);
    J->td = D_R_o_ca * (dxi_dtd / lambda) + obs.sqrt_information * obs.velocity_j;
  }
  return true;
}

namespace {

void writeVector(const Eigen::Vector2d& v, double* out) {
  if (out != nullptr) Eigen::Map<Eigen::Vector2d>{out} = v;
}

void writePose(const Eigen::Matrix<double, 2, 6>& J_tangent, const Se3& T, double* out) {
  if (out != nullptr) liftTangentJacobian<2>(J_tangent, T.quaternion(), out);
}

}  // namespace

bool ReprojectionTwoFrameOneCamFactor::Evaluate(double const* const* parameters, double* residuals,
                                                double** jacobians) const {
  const Se3 T_w_bi = poseFromParameters(parameters[0]);
  const Se3 T_w_bj = poseFromParameters(parameters[1]);
  const Se3 T_b_c = poseFromParameters(parameters[2]);
  Eigen::Vector2d r;
  ReprojectionJacobians J;
  J.want_cameras = jacobians != nullptr && jacobians[2] != nullptr;
  J.want_td = jacobians != nullptr && jacobians[4] != nullptr;
  if (!reprojectionResidual(obs_, T_w_bi, T_w_bj, T_b_c, T_b_c, parameters[3][0], parameters[4][0],
                            &r, jacobians != nullptr ? &J : nullptr)) {
    return false;
  }
  Eigen::Map<Eigen::Vector2d>{residuals} = r;
  if (jacobians == nullptr) return true;
  writePose(J.pose_i, T_w_bi, jacobians[0]);
  writePose(J.pose_j, T_w_bj, jacobians[1]);
  if (jacobians[2] != nullptr) writePose(J.cam_a + J.cam_o, T_b_c, jacobians[2]);
  writeVector(J.inverse_depth, jacobians[3]);
  writeVector(J.td, jacobians[4]);
  return true;
}

bool ReprojectionTwoFrameTwoCamFactor::Evaluate(double const* const* parameters, double* residuals,
                                                double** jacobians) const {
  const Se3 T_w_bi = poseFromParameters(parameters[0]);
  const Se3 T_w_bj = poseFromParameters(parameters[1]);
  const Se3 T_b_ca = poseFromParameters(parameters[2]);
  const Se3 T_b_co = poseFromParameters(parameters[3]);
  Eigen::Vector2d r;
  ReprojectionJacobians J;
  J.want_cameras = jacobians != nullptr && (jacobians[2] != nullptr || jacobians[3] != nullptr);
  J.want_td = jacobians != nullptr && jacobians[5] != nullptr;
  if (!reprojectionResidual(obs_, T_w_bi, T_w_bj, T_b_ca, T_b_co, parameters[4][0],
                            parameters[5][0], &r, jacobians != nullptr ? &J : nullptr)) {
    return false;
  }
  Eigen::Map<Eigen::Vector2d>{residuals} = r;
  if (jacobians == nullptr) return true;
  writePose(J.pose_i, T_w_bi, jacobians[0]);
  writePose(J.pose_j, T_w_bj, jacobians[1]);
  writePose(J.cam_a, T_b_ca, jacobians[2]);
  writePose(J.cam_o, T_b_co, jacobians[3]);
  writeVector(J.inverse_depth, jacobians[4]);
  writeVector(J.td, jacobians[5]);
  return true;
}

bool ReprojectionOneFrameTwoCamFactor::Evaluate(double const* const* parameters, double* residuals,
                                                double** jacobians) const {
  const Se3 T_b_ca = poseFromParameters(parameters[0]);
  const Se3 T_b_co = poseFromParameters(parameters[1]);
  Eigen::Vector2d r;
  ReprojectionJacobians J;
  J.want_cameras = jacobians != nullptr && (jacobians[0] != nullptr || jacobians[1] != nullptr);
  J.want_td = jacobians != nullptr && jacobians[3] != nullptr;
  if (!reprojectionResidual(obs_, Se3(), Se3(), T_b_ca, T_b_co, parameters[2][0], parameters[3][0],
                            &r, jacobians != nullptr ? &J : nullptr)) {
    return false;
  }
  Eigen::Map<Eigen::Vector2d>{residuals} = r;
  if (jacobians == nullptr) return true;
  writePose(J.cam_a, T_b_ca, jacobians[0]);
  writePose(J.cam_o, T_b_co, jacobians[1]);
  writeVector(J.inverse_depth, jacobians[2]);
  writeVector(J.td, jacobians[3]);
  return true;
}

}  // namespace walkvio::estimator
