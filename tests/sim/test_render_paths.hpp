#pragma once
// Camera poses along the simulator's three paths for renderer tests: square of side 6 m, circle of
// radius 3.8 m, figure-8 of two lobes of radius 1.9 m, all centred at the origin. The camera is
// 0.6 m above the ground, looks along the path heading and is pitched down by 10 deg.

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "walkvio/core/math.hpp"
#include "walkvio/core/se3.hpp"

namespace walkvio::sim::testing {

/// Camera (x right, y down, z forward) at (x, y, height) looking along yaw, pitched down.
inline Se3 forwardCamera(double x, double y, double yaw, double height_m = 0.6, double pitch_down_deg = 10.0) {
  Eigen::Matrix3d R_world_level;
  R_world_level.col(0) = Eigen::Vector3d(std::sin(yaw), -std::cos(yaw), 0.0);
  R_world_level.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
  R_world_level.col(2) = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Matrix3d R_level_cam =
      Eigen::AngleAxisd(-pitch_down_deg * kPi / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Se3(R_world_level * R_level_cam, Eigen::Vector3d(x, y, height_m));
}

/// count poses evenly spaced in arc length along the square (corners (+-3, +-3)), plus one pose
/// at each corner with the heading half way through the turn.
inline std::vector<Se3> squarePoses(int count) {
  const double half = 3.0;
  const std::vector<Eigen::Vector2d> corners = {{half, -half}, {half, half}, {-half, half}, {-half, -half}};
  std::vector<Se3> poses;
  const double side = 2.0 * half;
  for (int k = 0; k < count; ++k) {
    const double s = (k + 0.5) * 4.0 * side / count;
    const auto edge = static_cast<std::size_t>(s / side) % 4;
    const Eigen::Vector2d a = corners[edge];
    const Eigen::Vector2d b = corners[(edge + 1) % 4];
    const Eigen::Vector2d p = a + (b - a) * ((s - side * static_cast<double>(edge)) / side);
    poses.push_back(forwardCamera(p.x(), p.y(), std::atan2(b.y() - a.y(), b.x() - a.x())));
  }
  for (std::size_t c = 0; c < 4; ++c) {
    const double yaw_in = std::atan2(corners[c].y() - corners[(c + 3) % 4].y(), corners[c].x() - corners[(c + 3) % 4].x());
    poses.push_back(forwardCamera(corners[c].x(), corners[c].y(), yaw_in + kPi / 4.0));
  }
  return poses;
}

/// count poses on the circle of radius 3.8 m, counter-clockwise.
inline std::vector<Se3> circlePoses(int count) {
  std::vector<Se3> poses;
  for (int k = 0; k < count; ++k) {
    const double angle = 2.0 * kPi * (k + 0.5) / count;
    poses.push_back(forwardCamera(3.8 * std::cos(angle), 3.8 * std::sin(angle), angle + kPi / 2.0));
  }
  return poses;
}

/// count poses on the figure-8: a counter-clockwise lobe around (0, 1.9) then a clockwise lobe
/// around (0, -1.9), both through the origin.
inline std::vector<Se3> figure8Poses(int count) {
  const double r = 1.9;
  std::vector<Se3> poses;
  for (int k = 0; k < count; ++k) {
    const double f = 2.0 * (k + 0.5) / count;  // [0, 2): first lobe, then second
    const double angle = 2.0 * kPi * (f < 1.0 ? f : f - 1.0);
    if (f < 1.0) {
      const double theta = -kPi / 2.0 + angle;  // start at the origin, below the centre
      poses.push_back(forwardCamera(r * std::cos(theta), r + r * std::sin(theta), theta + kPi / 2.0));
    } else {
      const double theta = kPi / 2.0 - angle;  // start at the origin, above the centre
      poses.push_back(forwardCamera(r * std::cos(theta), -r + r * std::sin(theta), theta - kPi / 2.0));
    }
  }
  return poses;
}

}  // namespace walkvio::sim::testing
