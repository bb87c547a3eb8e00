#pragma once
// Reprojection factors of a feature with inverse depth lambda, anchored in the camera `a` of frame
// i where it was first seen at normalized image coordinates x_i = (u, v, 1), observed by camera `o`
// of frame j at x_j (VINS-Fusion's parametrization). Frames: world, body i / j, cameras via the
// extrinsics T_body_cam. Time offset td (camera stamp + td = IMU time) moves each observation along
// its image velocity: x(td) = x - (td - td_obs) vel.
//   P_a  = x_i(td) / lambda                                  point in camera a of frame i
//   P_w  = T_world_body_i T_body_cam_a P_a
//   P_o  = (T_world_body_j T_body_cam_o)^-1 P_w               point in camera o of frame j
//   r    = sqrt_info (P_o.xy / P_o.z - x_j(td).xy)            2-dim, normalized image plane
// evaluated as H_o = lambda P_o (translations times lambda, x_i not divided), which projects to
// the same pixel for lambda > 0 and stays defined through lambda = 0 and below: a solver step
// that takes a far point's lambda through 0 is judged by its cost instead of failing.
// Three factors (parameter blocks in order, sizes in brackets; poses and extrinsics on the
// PoseManifold):
//   TwoFrameOneCam  pose_i [7], pose_j [7], T_body_cam [7], lambda [1], td [1]      (a = o)
//   TwoFrameTwoCam  pose_i [7], pose_j [7], T_body_cam_a [7], T_body_cam_o [7], lambda [1], td [1]
//   OneFrameTwoCam  T_body_cam_a [7], T_body_cam_o [7], lambda [1], td [1]           (i = j,
//   stereo)
// and the stereo observation of frame j in one block, half the residual blocks of the window
// (Ceres' per-block cost and the Schur eliminator's per-row work dominate the solve):
//   TwoFrameStereo  pose_i [7], pose_j [7], T_body_cam0 [7], T_body_cam1 [7], lambda [1], td [1]
//                   r = [h(r_left); h(r_right)], 4-dim
// where h applies a Huber kernel of threshold delta to each camera's 2-dim residual on its own:
//   h(r) = r                                   |r| <= delta
//   h(r) = sqrt(2 delta |r| - delta^2) r / |r|  otherwise,   so |h(r)|^2 = rho_Huber(|r|^2)
// The cost equals that of the two-camera pair of blocks under Ceres' HuberLoss(delta), so the
// optimum is the same; only the Gauss-Newton model of an outlier differs (Ceres drops rho'').

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "walkvio/core/se3.hpp"

namespace walkvio::estimator {

/// One observation pair of a feature.
struct FeatureObservationPair {
  Eigen::Vector3d x_i;  ///< normalized coordinates in the anchor camera, z = 1
  Eigen::Vector3d x_j;  ///< normalized coordinates in the observing camera, z = 1
  Eigen::Vector2d velocity_i = Eigen::Vector2d::Zero();  ///< d(x_i)/dt [1/s]
  Eigen::Vector2d velocity_j = Eigen::Vector2d::Zero();
  double td_i_s = 0.0;  ///< td used when x_i was recorded [s]
  double td_j_s = 0.0;
  Eigen::Matrix2d sqrt_information = Eigen::Matrix2d::Identity();  ///< e.g. (focal / sigma_px) I
};

/// Jacobians of the weighted residual w.r.t. the tangent of each block. The extrinsics' and
/// td's are computed only when asked for (both are constant unless estimated online).
struct ReprojectionJacobians {
  bool want_cameras = true;
  bool want_td = true;
  Eigen::Matrix<double, 2, 6> pose_i;
  Eigen::Matrix<double, 2, 6> pose_j;
  Eigen::Matrix<double, 2, 6> cam_a;
  Eigen::Matrix<double, 2, 6> cam_o;
  Eigen::Vector2d inverse_depth;
  Eigen::Vector2d td;
};

/// The weighted residual and, if J is not null, its Jacobians. Returns false (and leaves r
/// unusable) when the point's ray is not in front of the observing camera (H_o.z <= 0).
bool reprojectionResidual(const FeatureObservationPair& obs, const Se3& T_world_body_i,
                          const Se3& T_world_body_j, const Se3& T_body_cam_a,
                          const Se3& T_body_cam_o, double inverse_depth, double td_s,
                          Eigen::Vector2d* r, ReprojectionJacobians* J = nullptr);

class ReprojectionTwoFrameOneCamFactor final : public ceres::SizedCostFunction<2, 7, 7, 7, 1, 1> {
 public:
  explicit ReprojectionTwoFrameOneCamFactor(const FeatureObservationPair& obs) : obs_(obs) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  FeatureObservationPair obs_;
};

class ReprojectionTwoFrameTwoCamFactor final
    : public ceres::SizedCostFunction<2, 7, 7, 7, 7, 1, 1> {
 public:
  explicit ReprojectionTwoFrameTwoCamFactor(const FeatureObservationPair& obs) : obs_(obs) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  FeatureObservationPair obs_;
};

class ReprojectionOneFrameTwoCamFactor final : public ceres::SizedCostFunction<2, 7, 7, 1, 1> {
 public:
  explicit ReprojectionOneFrameTwoCamFactor(const FeatureObservationPair& obs) : obs_(obs) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  FeatureObservationPair obs_;
};

/// The stereo pair (left and right camera of frame j, both anchored in the left camera of frame
/// i) in one 4-dim block, each camera's residual under its own Huber kernel (delta <= 0: none).
/// The anchor (x_i, velocity_i, td_i) is the left pair's; the right pair's is not read.
/// Use it without a Ceres loss.
class ReprojectionTwoFrameStereoFactor final
    : public ceres::SizedCostFunction<4, 7, 7, 7, 7, 1, 1> {
 public:
  ReprojectionTwoFrameStereoFactor(const FeatureObservationPair& left,
                                   const FeatureObservationPair& right, double huber_delta)
      : left_(left), right_(right), huber_delta_(huber_delta) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  FeatureObservationPair left_;
  FeatureObservationPair right_;
  double huber_delta_;
};

}  // namespace walkvio::estimator
