#include "walkvio/vision/stereo_geometry.hpp"

#include <cmath>
#include <limits>

#include "walkvio/core/so3.hpp"

namespace walkvio::vision {

Se3 stereoExtrinsics(const Se3& T_body_cam0, const Se3& T_body_cam1) {
  return T_body_cam0.inverse() * T_body_cam1;
}

Eigen::Matrix3d essentialMatrix(const Se3& T_cam1_cam0) {
  return so3::hat(T_cam1_cam0.translation()) * T_cam1_cam0.rotation();
}

double epipolarErrorPx(const Eigen::Matrix3d& E, const Eigen::Vector2d& xy0,
                       const Eigen::Vector2d& xy1, double fx0, double fy0) {
  // Line in normalised cam0 coordinates: l = E^T x1, l . x0 = 0. In pixels u = fx x + cx,
  // v = fy y + cy the same line has normal (l0 / fx, l1 / fy); the constant cancels in the
  // distance |l . x0| / |(l0 / fx, l1 / fy)|.
  const Eigen::Vector3d l = E.transpose() * Eigen::Vector3d(xy1.x(), xy1.y(), 1.0);
  const double norm = std::hypot(l.x() / fx0, l.y() / fy0);
  if (!(norm > 0.0)) return std::numeric_limits<double>::infinity();
  return std::abs(l.dot(Eigen::Vector3d(xy0.x(), xy0.y(), 1.0))) / norm;
}

std::optional<Eigen::Vector2d> rotatedDisparityPx(const Eigen::Vector2d& xy0,
                                                  const Eigen::Vector2d& xy1,
                                                  const Eigen::Matrix3d& R_cam0_cam1, double fx0,
                                                  double fy0) {
  const Eigen::Vector3d ray = R_cam0_cam1 * Eigen::Vector3d(xy1.x(), xy1.y(), 1.0);
  if (!(ray.z() > 0.0)) return std::nullopt;
  return Eigen::Vector2d(fx0 * (xy0.x() - ray.x() / ray.z()), fy0 * (xy0.y() - ray.y() / ray.z()));
}

}  // namespace walkvio::vision
