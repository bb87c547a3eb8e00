#pragma once
// Two-view geometry of a calibrated stereo pair (cam0 = left, cam1 = right).
// With T_cam1_cam0 = (R, t) mapping cam0 to cam1 coordinates, the undistorted normalised points
// x0 = (x, y, 1) of cam0 and x1 of cam1 seeing the same point satisfy x1^T E x0 = 0 with
//   E = [t]x R.
// The epipolar error of a match is the distance [px] of the undistorted left pixel K0 x0 from the
// epipolar line K0^-T E^T x1 in the left image.

#include <Eigen/Core>
#include <optional>

#include "walkvio/core/se3.hpp"

namespace walkvio::vision {

/// T_cam0_cam1 = T_body_cam0^-1 * T_body_cam1.
Se3 stereoExtrinsics(const Se3& T_body_cam0, const Se3& T_body_cam1);

/// E = [t_cam1_cam0]x R_cam1_cam0 (x1^T E x0 = 0).
Eigen::Matrix3d essentialMatrix(const Se3& T_cam1_cam0);

/// Distance [px] of the left undistorted pixel K0 x0 from the epipolar line of x1; K0 holds
/// fx0, fy0, cx0, cy0 of the left camera. Infinite if the line is undefined (x1 on the baseline).
double epipolarErrorPx(const Eigen::Matrix3d& E, const Eigen::Vector2d& xy0,
                       const Eigen::Vector2d& xy1, double fx0, double fy0);

/// Disparity of a stereo match in the left camera's orientation: the right ray x1 is rotated by
/// R_cam0_cam1 and rescaled to z = 1 (x1'), then (fx0 (x0 - x1'), fy0 (y0 - y1')) [px]. For a
/// right camera at +x of the left, the first is b fx0 / Z > 0 and the second near zero.
/// nullopt if the rotated ray does not point forward.
std::optional<Eigen::Vector2d> rotatedDisparityPx(const Eigen::Vector2d& xy0,
                                                  const Eigen::Vector2d& xy1,
                                                  const Eigen::Matrix3d& R_cam0_cam1, double fx0,
                                                  double fy0);

}  // namespace walkvio::vision
