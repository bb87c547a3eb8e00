#pragma once
// Ideal pinhole camera (D435i-like defaults, no distortion). Camera frame: x right, y down,
// z forward. Pixel coordinates: u right, v down, pixel centres at integers, so
//   u = fx * x / z + cx,   v = fy * y / z + cy.

#include <Eigen/Core>

namespace walkvio::sim {

struct PinholeCamera {
  int width = 640;     ///< [px]
  int height = 480;    ///< [px]
  double fx = 385.75;  ///< [px]
  double fy = 385.75;  ///< [px]
  double cx = 319.5;   ///< [px]
  double cy = 239.5;   ///< [px]

  /// Pixel of a point in the camera frame (requires p_cam.z() > 0).
  Eigen::Vector2d project(const Eigen::Vector3d& p_cam) const {
    return {fx * p_cam.x() / p_cam.z() + cx, fy * p_cam.y() / p_cam.z() + cy};
  }

  /// Ray direction through a pixel in the camera frame, scaled so that its z is 1.
  Eigen::Vector3d backproject(const Eigen::Vector2d& pixel) const {
    return {(pixel.x() - cx) / fx, (pixel.y() - cy) / fy, 1.0};
  }
};

}  // namespace walkvio::sim
