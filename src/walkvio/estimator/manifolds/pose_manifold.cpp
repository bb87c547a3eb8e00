#include "walkvio/estimator/manifolds/pose_manifold.hpp"

#include "walkvio/core/so3.hpp"

namespace walkvio::estimator {

Eigen::Matrix<double, 4, 3> quaternionPlusJacobian(const Eigen::Quaterniond& q) {
  // q (x) [d/2, 1]: vector part qw d/2 + qv x d/2 (+ qv), scalar part -qv . d/2 (+ qw).
  Eigen::Matrix<double, 4, 3> Q;
  Q.topRows<3>() = 0.5 * (q.w() * Eigen::Matrix3d::Identity() + so3::hat(q.vec()));
  Q.bottomRows<1>() = -0.5 * q.vec().transpose();
  return Q;
}

void poseToParameters(const Se3& T, double* x) {
  const Eigen::Vector3d& p = T.translation();
  const Eigen::Quaterniond& q = T.quaternion();
  x[0] = p.x();
  x[1] = p.y();
  x[2] = p.z();
  x[3] = q.x();
  x[4] = q.y();
  x[5] = q.z();
  x[6] = q.w();
}

bool PoseManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  const Eigen::Map<const Eigen::Vector3d> p(x);
  const Eigen::Map<const Eigen::Quaterniond> q(x + 3);
  const Eigen::Map<const Eigen::Vector3d> dp(delta);
  const Eigen::Map<const Eigen::Vector3d> dtheta(delta + 3);
  Eigen::Map<Eigen::Vector3d> p_out(x_plus_delta);
  Eigen::Map<Eigen::Quaterniond> q_out(x_plus_delta + 3);
  p_out = p + dp;
  q_out = (q * so3::expQuat(dtheta)).normalized();
  return true;
}

bool PoseManifold::PlusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 7, 6, Eigen::RowMajor>> J(jacobian);
  J.setZero();
  J.topLeftCorner<3, 3>().setIdentity();
  J.bottomRightCorner<4, 3>() = quaternionPlusJacobian(Eigen::Map<const Eigen::Quaterniond>(x + 3));
  return true;
}

bool PoseManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  const Eigen::Map<const Eigen::Quaterniond> q_x(x + 3);
  const Eigen::Map<const Eigen::Quaterniond> q_y(y + 3);
  Eigen::Map<Eigen::Matrix<double, 6, 1>> d(y_minus_x);
  d.head<3>() = Eigen::Map<const Eigen::Vector3d>(y) - Eigen::Map<const Eigen::Vector3d>(x);
  d.tail<3>() = so3::log(Eigen::Quaterniond(q_x.conjugate() * q_y));
  return true;
}

bool PoseManifold::MinusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> J(jacobian);
  J.setZero();
  J.topLeftCorner<3, 3>().setIdentity();
  J.bottomRightCorner<3, 4>() =
      4.0 * quaternionPlusJacobian(Eigen::Map<const Eigen::Quaterniond>(x + 3)).transpose();
  return true;
}

}  // namespace walkvio::estimator
