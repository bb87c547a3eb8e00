#pragma once
// SO(3) helpers on Eigen (Hamilton quaternions). Tangent vectors are rotation vectors in rad;
// perturbations are on the right: R * Exp(phi).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace walkvio::so3 {

/// [w]x such that hat(w) * v = w.cross(v).
Eigen::Matrix3d hat(const Eigen::Vector3d& w);

/// Exp: rotation vector phi [rad] -> unit quaternion; exact near zero.
Eigen::Quaterniond expQuat(const Eigen::Vector3d& phi);
/// Exp: rotation vector phi [rad] -> rotation matrix.
Eigen::Matrix3d exp(const Eigen::Vector3d& phi);

/// Log: unit quaternion -> rotation vector with angle in [0, pi].
Eigen::Vector3d log(const Eigen::Quaterniond& q);
/// Log: rotation matrix -> rotation vector with angle in [0, pi].
Eigen::Vector3d log(const Eigen::Matrix3d& R);

/// Right Jacobian J_r(phi): Exp(phi + d) ~= Exp(phi) Exp(J_r(phi) d).
Eigen::Matrix3d rightJacobian(const Eigen::Vector3d& phi);
/// Inverse of the right Jacobian: Log(Exp(phi) Exp(d)) ~= phi + J_r^-1(phi) d.
Eigen::Matrix3d rightJacobianInverse(const Eigen::Vector3d& phi);

/// Rotation angle of R in [0, pi], from its trace: acos((tr R - 1) / 2), clamped.
double angleFromTrace(const Eigen::Matrix3d& R);

/// Rotation about world z by yaw [rad].
Eigen::Matrix3d rotZ(double yaw);

/// Yaw of R in a z-y-x (yaw-pitch-roll) decomposition: atan2(R(1,0), R(0,0)).
double yaw(const Eigen::Matrix3d& R);

}  // namespace walkvio::so3
