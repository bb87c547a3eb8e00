#include "walkvio/estimator/factors/imu_factor.hpp"

#include <Eigen/Cholesky>

#include "walkvio/core/so3.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"

namespace walkvio::estimator {

using imu::kBa;
using imu::kBg;
using imu::kP;
using imu::kR;
using imu::kV;

Vector15d imuResidual(const imu::Preintegration& pre, const Eigen::Vector3d& g_world,
                      const NavState& si, const NavState& sj, ImuResidualJacobians* J) {
  using so3::hat;
  const double T = pre.deltaTimeS();
  const Eigen::Vector3d dba = si.accel_bias - pre.linearizationAccelBias();
  const Eigen::Vector3d dbg = si.gyro_bias - pre.linearizationGyroBias();
  const imu::Matrix15d& Jb = pre.jacobian();

  const Eigen::Matrix3d Ri = si.q_world_body.toRotationMatrix();
  const Eigen::Matrix3d Rj = sj.q_world_body.toRotationMatrix();
  const Eigen::Vector3d phi_bg = Jb.block<3, 3>(kR, kBg) * dbg;
  const Eigen::Matrix3d dR_corr = pre.deltaQ().toRotationMatrix() * so3::exp(phi_bg);
  const Eigen::Vector3d P =
      sj.p_world_body - si.p_world_body - si.v_world_body * T - 0.5 * g_world * T * T;
  const Eigen::Vector3d V = sj.v_world_body - si.v_world_body - g_world * T;
  const Eigen::Matrix3d E = dR_corr.transpose() * Ri.transpose() * Rj;

  Vector15d r;
  r.segment<3>(kP) = Ri.transpose() * P -
                     (pre.deltaP() + Jb.block<3, 3>(kP, kBa) * dba + Jb.block<3, 3>(kP, kBg) * dbg);
  r.segment<3>(kR) = so3::log(E);
  r.segment<3>(kV) = Ri.transpose() * V -
                     (pre.deltaV() + Jb.block<3, 3>(kV, kBa) * dba + Jb.block<3, 3>(kV, kBg) * dbg);
  r.segment<3>(kBa) = sj.accel_bias - si.accel_bias;
  r.segment<3>(kBg) = sj.gyro_bias - si.gyro_bias;
  if (J == nullptr) return r;

  const Eigen::Matrix3d Jr_inv = so3::rightJacobianInverse(r.segment<3>(kR));
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();

  J->pose_i.setZero();
  J->pose_i.block<3, 3>(kP, 0) = -Ri.transpose();
  J->pose_i.block<3, 3>(kP, 3) = hat(Ri.transpose() * P);
  J->pose_i.block<3, 3>(kR, 3) = -Jr_inv * Rj.transpose() * Ri;
  J->pose_i.block<3, 3>(kV, 3) = hat(Ri.transpose() * V);

  J->speed_bias_i.setZero();
  J->speed_bias_i.block<3, 3>(kP, 0) = -Ri.transpose() * T;
  J->speed_bias_i.block<3, 3>(kP, 3) = -Jb.block<3, 3>(kP, kBa);
  J->speed_bias_i.block<3, 3>(kP, 6) = -Jb.block<3, 3>(kP, kBg);
  J->speed_bias_i.block<3, 3>(kR, 6) =
      -Jr_inv * E.transpose() * so3::rightJacobian(phi_bg) * Jb.block<3, 3>(kR, kBg);
  J->speed_bias_i.block<3, 3>(kV, 0) = -Ri.transpose();
  J->speed_bias_i.block<3, 3>(kV, 3) = -Jb.block<3, 3>(kV, kBa);
  J->speed_bias_i.block<3, 3>(kV, 6) = -Jb.block<3, 3>(kV, kBg);
  J->speed_bias_i.block<3, 3>(kBa, 3) = -I;
  J->speed_bias_i.block<3, 3>(kBg, 6) = -I;

  J->pose_j.setZero();
  J->pose_j.block<3, 3>(kP, 0) = Ri.transpose();
  J->pose_j.block<3, 3>(kR, 3) = Jr_inv;

  J->speed_bias_j.setZero();
  J->speed_bias_j.block<3, 3>(kV, 0) = Ri.transpose();
  J->speed_bias_j.block<3, 3>(kBa, 3) = I;
  J->speed_bias_j.block<3, 3>(kBg, 6) = I;
  return r;
}

ImuFactor::ImuFactor(const imu::Preintegration& preintegration, const Eigen::Vector3d& g_world)
    : preintegration_(preintegration), g_world_(g_world) {
  // sqrt_info^T sqrt_info = P^-1, with sqrt_info upper triangular from the Cholesky of P^-1.
  const Eigen::Matrix<double, 15, 15> information = preintegration.covariance().inverse();
  sqrt_information_ = information.llt().matrixL().transpose();
}

bool ImuFactor::Evaluate(double const* const* parameters, double* residuals,
                         double** jacobians) const {
  const NavState si = navStateFromParameters(parameters[0], parameters[1]);
  const NavState sj = navStateFromParameters(parameters[2], parameters[3]);
  ImuResidualJacobians J;
  const bool want_jacobians = jacobians != nullptr;
  const Vector15d r = imuResidual(preintegration_, g_world_, si, sj, want_jacobians ? &J : nullptr);
  Eigen::Map<Vector15d>{residuals} = sqrt_information_ * r;
  if (!want_jacobians) return true;
  if (jacobians[0] != nullptr) {
    liftTangentJacobian<15>(sqrt_information_ * J.pose_i, si.q_world_body, jacobians[0]);
  }
  if (jacobians[1] != nullptr) {
    Eigen::Map<Eigen::Matrix<double, 15, 9, Eigen::RowMajor>>{jacobians[1]} =
        sqrt_information_ * J.speed_bias_i;
  }
  if (jacobians[2] != nullptr) {
    liftTangentJacobian<15>(sqrt_information_ * J.pose_j, sj.q_world_body, jacobians[2]);
  }
  if (jacobians[3] != nullptr) {
    Eigen::Map<Eigen::Matrix<double, 15, 9, Eigen::RowMajor>>{jacobians[3]} =
        sqrt_information_ * J.speed_bias_j;
  }
  return true;
}

}  // namespace walkvio::estimator
