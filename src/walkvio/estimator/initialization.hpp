#pragma once
// Stereo-inertial initialization: gravity from the mean accelerometer reading, window
// poses by PnP on stereo-triangulated points, the gyroscope bias from the preintegrated rotations.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "walkvio/core/se3.hpp"
#include "walkvio/estimator/window_state.hpp"

namespace walkvio::estimator {

/// R_world_body with zero yaw that maps the mean specific force (body) onto +z of the world:
/// at rest the accelerometer reads -g_world = (0, 0, +9.81) in world coordinates.
Eigen::Quaterniond gravityAlignedRotation(const Eigen::Vector3d& mean_accel_body);

/// Camera pose T_world_cam from world points and their normalized image coordinates (RANSAC then
/// iterative refinement, starting from `guess`). nullopt with fewer than 6 inliers.
std::optional<Se3> solvePnP(const std::vector<Eigen::Vector3d>& points_world,
                            const std::vector<Eigen::Vector2d>& xy_normalized,
                            const Se3& T_world_cam_guess, double focal_px);

/// Gyroscope bias correction minimizing sum_i |Log(dR_i(b)^T R_{i-1}^T R_i)|^2 over the window
/// frames 1..newest (first order in the bias, the visual rotations held fixed).
Eigen::Vector3d solveGyroBiasCorrection(const WindowState& window, int newest);

}  // namespace walkvio::estimator
