#pragma once
// Rigid transforms T_a_b: p_a = T_a_b * p_b.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace walkvio {

/// A rigid transform stored as a unit quaternion and a translation.
class Se3 {
 public:
  Se3() : q_(Eigen::Quaterniond::Identity()), t_(Eigen::Vector3d::Zero()) {}
  /// q is normalized on construction.
  Se3(const Eigen::Quaterniond& q, const Eigen::Vector3d& t) : q_(q.normalized()), t_(t) {}
  Se3(const Eigen::Matrix3d& R, const Eigen::Vector3d& t)
      : q_(Eigen::Quaterniond(R).normalized()), t_(t) {}

  static Se3 identity() { return Se3(); }
  /// From a 4x4 homogeneous matrix (its rotation block must be orthonormal).
  static Se3 fromMatrix(const Eigen::Matrix4d& T);

  const Eigen::Quaterniond& quaternion() const { return q_; }
  Eigen::Matrix3d rotation() const { return q_.toRotationMatrix(); }
  const Eigen::Vector3d& translation() const { return t_; }
  Eigen::Matrix4d matrix() const;

  Se3 inverse() const;
  /// T_a_c = T_a_b * T_b_c.
  Se3 operator*(const Se3& T_b_c) const;
  /// p_a = T_a_b * p_b.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p_b) const { return q_ * p_b + t_; }

 private:
  Eigen::Quaterniond q_;
  Eigen::Vector3d t_;
};

}  // namespace walkvio
