#include "walkvio/core/se3.hpp"

namespace walkvio {

Se3 Se3::fromMatrix(const Eigen::Matrix4d& T) {
  return Se3(Eigen::Matrix3d(T.topLeftCorner<3, 3>()), Eigen::Vector3d(T.topRightCorner<3, 1>()));
}

Eigen::Matrix4d Se3::matrix() const {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = rotation();
  T.topRightCorner<3, 1>() = t_;
  return T;
}

Se3 Se3::inverse() const {
  const Eigen::Quaterniond q_inv = q_.conjugate();
  return Se3(q_inv, -(q_inv * t_));
}

Se3 Se3::operator*(const Se3& T_b_c) const { return Se3(q_ * T_b_c.q_, q_ * T_b_c.t_ + t_); }

}  // namespace walkvio
