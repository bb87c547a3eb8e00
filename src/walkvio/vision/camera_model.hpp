#pragma once
// Camera models of the visual front end: pinhole projection with
//   kNone               no distortion:             x_d = x
//   kRadialTangential   EuRoC / OpenCV (k1 k2 p1 p2), r^2 = x^2 + y^2:
//     x_d = x (1 + k1 r^2 + k2 r^4) + 2 p1 x y + p2 (r^2 + 2 x^2)
//     y_d = y (1 + k1 r^2 + k2 r^4) + p1 (r^2 + 2 y^2) + 2 p2 x y
//   kEquidistant        Kannala-Brandt / OpenCV fisheye (k1..k4), theta = angle from the axis:
//     theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8),
//     (x_d, y_d) = theta_d * (x, y) / r
// followed by u = fx x_d + cx, v = fy y_d + cy. (x, y) = (X/Z, Y/Z) are the undistorted normalised
// coordinates of a point (X, Y, Z) in the camera frame (x right, y down, z forward); pixel centres
// at integers. Undistortion inverts the distortion by Newton's method to below 1e-9 px.
// The model knows nothing of files: io/camera_yaml fills CameraIntrinsics.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "walkvio/core/se3.hpp"

namespace walkvio::vision {

enum class DistortionModel { kNone, kRadialTangential, kEquidistant };

/// "none", "radial-tangential", "equidistant".
std::string toString(DistortionModel model);

struct CameraIntrinsics {
  int width = 640;     ///< [px]
  int height = 480;    ///< [px]
  double fx = 385.75;  ///< [px]
  double fy = 385.75;  ///< [px]
  double cx = 319.5;   ///< [px]
  double cy = 239.5;   ///< [px]
  DistortionModel model = DistortionModel::kNone;
  std::array<double, 4> distortion{0.0, 0.0, 0.0, 0.0};  ///< k1 k2 p1 p2, or k1..k4 (equidistant)
};

/// An undistorted pinhole camera (e.g. the simulator's).
inline CameraIntrinsics pinholeIntrinsics(int width, int height, double fx, double fy, double cx,
                                          double cy) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = fx;
  k.fy = fy;
  k.cx = cx;
  k.cy = cy;
  return k;
}

/// One camera as read from a calibration file.
struct CameraCalibration {
  std::string name;  ///< e.g. "cam0"
  CameraIntrinsics intrinsics;
  std::optional<Se3> T_body_cam;  ///< absent where the file holds no extrinsics (VINS-Fusion)
  double rate_hz = 0.0;           ///< 0: not given
};

class CameraModel {
 public:
  /// Throws walkvio::InvalidArgument for a non-positive size or focal length, or non-finite values.
  explicit CameraModel(const CameraIntrinsics& intrinsics);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  int width() const { return intrinsics_.width; }
  int height() const { return intrinsics_.height; }

  /// Distortion on normalised coordinates, x_d = d(x); fills J = dx_d/dx when given.
  /// kEquidistant treats xy as the point (x, y, 1).
  Eigen::Vector2d distort(const Eigen::Vector2d& xy, Eigen::Matrix2d* J_xd_xy = nullptr) const;

  /// Inverse of distort by Newton's method; nullopt if it does not converge to < 1e-9 px.
  std::optional<Eigen::Vector2d> undistort(const Eigen::Vector2d& xy_distorted) const;

  /// Pixel of a point in the camera frame; nullopt for a point behind the camera (z <= 0, or for
  /// kEquidistant a ray at >= 180 deg from the axis) .
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_cam) const;

  /// Pixel of undistorted normalised coordinates (the point (x, y, 1)).
  Eigen::Vector2d normalizedToPixel(const Eigen::Vector2d& xy) const;

  /// Undistorted normalised coordinates (x, y) = (X/Z, Y/Z) seen at a pixel; nullopt if the
  /// undistortion fails or (kEquidistant) the ray is not in front of the camera.
  std::optional<Eigen::Vector2d> pixelToNormalized(const Eigen::Vector2d& uv) const;

  /// Unit bearing in the camera frame seen at a pixel (kEquidistant: also beyond 90 deg).
  std::optional<Eigen::Vector3d> unproject(const Eigen::Vector2d& uv) const;

  /// Pixel of undistorted normalised coordinates in an ideal camera with this camera's fx, fy,
  /// cx, cy and no distortion ("undistorted pixel").
  Eigen::Vector2d undistortedPixel(const Eigen::Vector2d& xy) const {
    return {intrinsics_.fx * xy.x() + intrinsics_.cx, intrinsics_.fy * xy.y() + intrinsics_.cy};
  }

  /// Inside [border, width - 1 - border] x [border, height - 1 - border].
  bool inImage(const Eigen::Vector2d& uv, double border_px = 0.0) const;

 private:
  /// theta_d(theta) of the equidistant model and its derivative.
  double equidistantThetaD(double theta, double* dthetad_dtheta) const;
  /// Solves theta_d(theta) = theta_d for theta in [0, pi); nullopt without convergence.
  std::optional<double> equidistantTheta(double theta_d) const;

  CameraIntrinsics intrinsics_;
  double tolerance_normalized_;  // 1e-9 px expressed in normalised coordinates
};

}  // namespace walkvio::vision
