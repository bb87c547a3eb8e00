#pragma once
// The pose manifold of every pose parameter block (body poses T_world_body and extrinsics
// T_body_cam): ambient x = [p (3), q (4, Eigen order x y z w)], tangent d = [dp (3), dtheta (3)]:
//   x [+] d = [p + dp, q (x) Exp(dtheta)]          (position additive, rotation right-perturbed)
//   y [-] x = [p_y - p_x, Log(q_x^-1 (x) q_y)]
// Cost functions compute Jacobians w.r.t. the tangent and lift them to the ambient space with
// liftTangentJacobian, so that J_ambient * PlusJacobian = J_tangent exactly.

#include <ceres/manifold.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walkvio/core/se3.hpp"

namespace walkvio::estimator {

constexpr int kPoseSize = 7;
constexpr int kPoseTangentSize = 6;

/// d(q (x) Exp(d)) / dd at d = 0 (4x3, rows x y z w); Q^T Q = I / 4 for a unit q.
Eigen::Matrix<double, 4, 3> quaternionPlusJacobian(const Eigen::Quaterniond& q);

/// Converts a Jacobian w.r.t. the pose tangent [dp, dtheta] (R x 6) into the ambient Jacobian
/// (R x 7) expected by Ceres: J_amb = J_tan * blockdiag(I, 4 Q^T).
template <int R>
void liftTangentJacobian(const Eigen::Matrix<double, R, 6>& J_tangent, const Eigen::Quaterniond& q,
                         double* ambient_row_major) {
  Eigen::Map<Eigen::Matrix<double, R, 7, Eigen::RowMajor>> J(ambient_row_major);
  J.template leftCols<3>() = J_tangent.template leftCols<3>();
  J.template rightCols<4>() =
      J_tangent.template rightCols<3>() * (4.0 * quaternionPlusJacobian(q).transpose());
}

/// Reads a pose block.
inline Se3 poseFromParameters(const double* x) {
  return Se3(Eigen::Quaterniond(x[6], x[3], x[4], x[5]), Eigen::Vector3d(x[0], x[1], x[2]));
}
/// Writes a pose block.
void poseToParameters(const Se3& T, double* x);

class PoseManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return kPoseSize; }
  int TangentSize() const override { return kPoseTangentSize; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace walkvio::estimator
