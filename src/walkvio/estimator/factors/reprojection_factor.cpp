#include "walkvio/estimator/factors/reprojection_factor.hpp"

#include <cmath>

#include "walkvio/core/so3.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"

namespace walkvio::estimator {

namespace {

/// The anchored point carried into body j, in homogeneous form: every point of the chain times
/// lambda, H = lambda P, so the translations are scaled by lambda and x_i is not divided by it:
///   H_bi = R_b_ca x_i + lambda t_b_ca,  H_bj = R_bj_w (R_w_bi H_bi + lambda (p_i - p_j)).
/// The projection H.xy / H.z equals P.xy / P.z for lambda > 0 and goes on smoothly through
/// lambda = 0 (a point at infinity) to lambda < 0: a Gauss-Newton step that takes a far point's
/// lambda through 0 can be evaluated (and judged by its cost) instead of failing the whole step.
struct AnchoredPoint {
  Eigen::Vector3d x_i;  ///< anchor observation at td
  double lambda;
  Eigen::Matrix3d R_w_bi, R_bj_w, R_b_ca;
  Eigen::Vector3d H_bi, H_bj;
  Eigen::Vector3d dH_bj_dlambda;  ///< R_bj_w (R_w_bi t_b_ca + p_i - p_j)
};

void anchorPoint(const FeatureObservationPair& obs, const Se3& T_w_bi, const Se3& T_w_bj,
                 const Se3& T_b_ca, double lambda, double td, AnchoredPoint* p) {
  p->x_i = obs.x_i;
  p->x_i.head<2>() -= (td - obs.td_i_s) * obs.velocity_i;
  p->lambda = lambda;
  p->R_w_bi = T_w_bi.rotation();
  p->R_bj_w = T_w_bj.rotation().transpose();
  p->R_b_ca = T_b_ca.rotation();
  p->H_bi = p->R_b_ca * p->x_i + lambda * T_b_ca.translation();
  const Eigen::Vector3d dp = T_w_bi.translation() - T_w_bj.translation();
  p->H_bj = p->R_bj_w * (p->R_w_bi * p->H_bi + lambda * dp);
  p->dH_bj_dlambda = p->R_bj_w * (p->R_w_bi * T_b_ca.translation() + dp);
}

/// The residual of observing camera o (observation obs.x_j) and its Jacobians. False when the
/// point's ray is not in front of the camera: H_o = R_o_b (H_bj - lambda t_b_co) needs H_o.z > 0.
bool observe(const AnchoredPoint& p, const FeatureObservationPair& obs, const Se3& T_b_co,
             double td, Eigen::Vector2d* r, ReprojectionJacobians* J) {
  using so3::hat;
  const Eigen::Matrix3d R_o_b = T_b_co.rotation().transpose();
  const Eigen::Vector3d H_o = R_o_b * (p.H_bj - p.lambda * T_b_co.translation());
  if (!(H_o.z() > 1e-9) || !std::isfinite(p.lambda)) return false;
  Eigen::Vector2d x_j = obs.x_j.head<2>();
  x_j -= (td - obs.td_j_s) * obs.velocity_j;

  *r = obs.sqrt_information * (H_o.head<2>() / H_o.z() - x_j);
  if (J == nullptr) return true;

  // d(x/z, y/z)/dH, weighted.
  Eigen::Matrix<double, 2, 3> D;
  const double iz = 1.0 / H_o.z();
  D << iz, 0.0, -H_o.x() * iz * iz, 0.0, iz, -H_o.y() * iz * iz;
  D = obs.sqrt_information * D;

  const Eigen::Matrix3d R_o_w = R_o_b * p.R_bj_w;
  const Eigen::Matrix3d R_o_bi = R_o_w * p.R_w_bi;  // camera o of j <- body i

  // Pose i: H_w = R_w_bi Exp(dth) H_bi + lambda (p_i + dp).
  const Eigen::Matrix<double, 2, 3> D_R_o_w = D * R_o_w;
  J->pose_i.leftCols<3>() = p.lambda * D_R_o_w;
  J->pose_i.rightCols<3>() = D * (-R_o_bi * hat(p.H_bi));
  // Pose j: H_bj = Exp(-dth) R_bj_w (H_w - lambda (p_j + dp)).
  J->pose_j.leftCols<3>() = -p.lambda * D_R_o_w;
  J->pose_j.rightCols<3>() = D * R_o_b * hat(p.H_bj);
  const Eigen::Matrix<double, 2, 3> D_R_o_ca = D * (R_o_bi * p.R_b_ca);  // d r / d x_i
  if (J->want_cameras) {
    // Anchor camera: H_bi = R_b_ca Exp(dth) x_i + lambda (t_b_ca + dt).
    J->cam_a.leftCols<3>() = p.lambda * D * R_o_bi;
    J->cam_a.rightCols<3>() = -D_R_o_ca * hat(p.x_i);
    // Observing camera: H_o = Exp(-dth) R_o_b (H_bj - lambda (t_b_co + dt)).
    J->cam_o.leftCols<3>() = -p.lambda * D * R_o_b;
    J->cam_o.rightCols<3>() = D * hat(H_o);
  }
  // Inverse depth: dH_o/dlambda = R_o_b (dH_bj/dlambda - t_b_co).
  J->inverse_depth = D * (R_o_b * (p.dH_bj_dlambda - T_b_co.translation()));
  if (J->want_td) {
    // Time offset: dx_i/dtd = -vel_i, dx_j/dtd = -vel_j (enters r with a minus).
    const Eigen::Vector3d dxi_dtd(-obs.velocity_i.x(), -obs.velocity_i.y(), 0.0);
    J->td = D_R_o_ca * dxi_dtd + obs.sqrt_information * obs.velocity_j;
  }
  return true;
}

void writeVector(const Eigen::Vector2d& v, double* out) {
  if (out != nullptr) Eigen::Map<Eigen::Vector2d>{out} = v;
}

void writePose(const Eigen::Matrix<double, 2, 6>& J_tangent, const Se3& T, double* out) {
  if (out != nullptr) liftTangentJacobian<2>(J_tangent, T.quaternion(), out);
}

/// The Huber kernel of one camera's residual, h(r) (header), and dh/dr:
///   dh/dr = (f / n) (I - u u^T) + f' u u^T,  n = |r|, u = r / n, f = sqrt(2 delta n - delta^2),
///   f' = delta / f.
/// Inliers (dh/dr = I, most residuals) skip the products.
class HuberKernel {
 public:
  HuberKernel(double delta, Eigen::Vector2d* r) {
    const double n = r->norm();
    if (!(delta > 0.0) || n <= delta) return;
    const double f = std::sqrt(2.0 * delta * n - delta * delta);
    const Eigen::Vector2d u = *r / n;
    const Eigen::Matrix2d uut = u * u.transpose();
    *r = f * u;
    dh_dr_ = f / n * (Eigen::Matrix2d::Identity() - uut) + delta / f * uut;
    inlier_ = false;
  }
  template <int C>
  Eigen::Matrix<double, 2, C> apply(const Eigen::Matrix<double, 2, C>& J) const {
    if (inlier_) return J;
    return dh_dr_ * J;
  }

 private:
  bool inlier_ = true;
  Eigen::Matrix2d dh_dr_;
};

}  // namespace

bool reprojectionResidual(const FeatureObservationPair& obs, const Se3& T_w_bi, const Se3& T_w_bj,
                          const Se3& T_b_ca, const Se3& T_b_co, double lambda, double td,
                          Eigen::Vector2d* r, ReprojectionJacobians* J) {
  AnchoredPoint p;
  anchorPoint(obs, T_w_bi, T_w_bj, T_b_ca, lambda, td, &p);
  return observe(p, obs, T_b_co, td, r, J);
}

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

bool ReprojectionTwoFrameStereoFactor::Evaluate(double const* const* parameters, double* residuals,
                                                double** jacobians) const {
  const Se3 T_w_bi = poseFromParameters(parameters[0]);
  const Se3 T_w_bj = poseFromParameters(parameters[1]);
  const Se3 T_b_c0 = poseFromParameters(parameters[2]);
  const Se3 T_b_c1 = poseFromParameters(parameters[3]);
  const double td = parameters[5][0];
  ReprojectionJacobians J_left, J_right;
  J_left.want_cameras = J_right.want_cameras =
      jacobians != nullptr && (jacobians[2] != nullptr || jacobians[3] != nullptr);
  J_left.want_td = J_right.want_td = jacobians != nullptr && jacobians[5] != nullptr;
  // Both residuals share the anchor (x_i, td_i and velocity_i are the left pair's).
  AnchoredPoint p;
  Eigen::Vector2d r_left, r_right;
  anchorPoint(left_, T_w_bi, T_w_bj, T_b_c0, parameters[4][0], td, &p);
  if (!observe(p, left_, T_b_c0, td, &r_left, jacobians != nullptr ? &J_left : nullptr) ||
      !observe(p, right_, T_b_c1, td, &r_right, jacobians != nullptr ? &J_right : nullptr)) {
    return false;
  }
  const HuberKernel k_left(huber_delta_, &r_left);
  const HuberKernel k_right(huber_delta_, &r_right);
  Eigen::Map<Eigen::Vector4d> r(residuals);
  r << r_left, r_right;
  if (jacobians == nullptr) return true;
  Eigen::Matrix<double, 4, 6> J;
  if (jacobians[0] != nullptr) {
    J << k_left.apply(J_left.pose_i), k_right.apply(J_right.pose_i);
    liftTangentJacobian<4>(J, T_w_bi.quaternion(), jacobians[0]);
  }
  if (jacobians[1] != nullptr) {
    J << k_left.apply(J_left.pose_j), k_right.apply(J_right.pose_j);
    liftTangentJacobian<4>(J, T_w_bj.quaternion(), jacobians[1]);
  }
  // Camera 0 is the anchor camera of both and the observing camera of the left residual.
  if (jacobians[2] != nullptr) {
    J << k_left.apply<6>(J_left.cam_a + J_left.cam_o), k_right.apply(J_right.cam_a);
    liftTangentJacobian<4>(J, T_b_c0.quaternion(), jacobians[2]);
  }
  if (jacobians[3] != nullptr) {
    J << Eigen::Matrix<double, 2, 6>::Zero(), k_right.apply(J_right.cam_o);
    liftTangentJacobian<4>(J, T_b_c1.quaternion(), jacobians[3]);
  }
  if (jacobians[4] != nullptr) {
    Eigen::Map<Eigen::Vector4d>(jacobians[4]) << k_left.apply<1>(J_left.inverse_depth),
        k_right.apply<1>(J_right.inverse_depth);
  }
  if (jacobians[5] != nullptr) {
    Eigen::Map<Eigen::Vector4d>(jacobians[5]) << k_left.apply<1>(J_left.td),
        k_right.apply<1>(J_right.td);
  }
  return true;
}

}  // namespace walkvio::estimator
