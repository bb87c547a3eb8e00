#include "walkvio/vision/camera_model.hpp"

#include <algorithm>
#include <cmath>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/math.hpp"

namespace walkvio::vision {
namespace {

constexpr double kUndistortTolerancePx = 1e-9;  // required residual of the inverse
constexpr int kMaxNewtonIterations = 50;
constexpr double kSmallRadius = 1e-6;  // below: Taylor expansion of theta_d / r

bool finite(double v) { return std::isfinite(v); }

}  // namespace

std::string toString(DistortionModel model) {
  switch (model) {
    case DistortionModel::kNone:
      return "none";
    case DistortionModel::kRadialTangential:
      return "radial-tangential";
    case DistortionModel::kEquidistant:
      return "equidistant";
  }
  return "unknown";
}

CameraModel::CameraModel(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  const auto& k = intrinsics_;
  if (k.width <= 0 || k.height <= 0) {
    throw InvalidArgument("camera model: image size must be positive, got " +
                          std::to_string(k.width) + "x" + std::to_string(k.height));
  }
  if (!(k.fx > 0.0) || !(k.fy > 0.0) || !finite(k.fx) || !finite(k.fy)) {
    throw InvalidArgument("camera model: focal lengths must be finite and positive");
  }
  if (!finite(k.cx) || !finite(k.cy)) {
    throw InvalidArgument("camera model: principal point must be finite");
  }
  for (const double d : k.distortion) {
    if (!finite(d)) throw InvalidArgument("camera model: distortion coefficients must be finite");
  }
  tolerance_normalized_ = kUndistortTolerancePx / std::max(k.fx, k.fy);
}

double CameraModel::equidistantThetaD(double theta, double* dthetad_dtheta) const {
  const auto& d = intrinsics_.distortion;
  const double t2 = theta * theta;
  // theta_d = theta + k1 t^3 + k2 t^5 + k3 t^7 + k4 t^9 (Horner in t^2).
  const double poly = 1.0 + t2 * (d[0] + t2 * (d[1] + t2 * (d[2] + t2 * d[3])));
  if (dthetad_dtheta != nullptr) {
    *dthetad_dtheta =
        1.0 + t2 * (3.0 * d[0] + t2 * (5.0 * d[1] + t2 * (7.0 * d[2] + t2 * 9.0 * d[3])));
  }
  return theta * poly;
}

std::optional<double> CameraModel::equidistantTheta(double theta_d) const {
  double theta = theta_d;
  for (int i = 0; i < kMaxNewtonIterations; ++i) {
    double slope = 0.0;
    const double residual = equidistantThetaD(theta, &slope) - theta_d;
    if (std::abs(residual) < 1e-3 * tolerance_normalized_) break;
    if (!(slope > 0.0)) return std::nullopt;
    theta -= residual / slope;
    theta = std::clamp(theta, 0.0, kPi);
  }
  if (std::abs(equidistantThetaD(theta, nullptr) - theta_d) > tolerance_normalized_) {
    return std::nullopt;
  }
  return theta;
}

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& xy, Eigen::Matrix2d* J_xd_xy) const {
  const auto& d = intrinsics_.distortion;
  const double x = xy.x();
  const double y = xy.y();
  switch (intrinsics_.model) {
    case DistortionModel::kNone:
      if (J_xd_xy != nullptr) J_xd_xy->setIdentity();
      return xy;
    case DistortionModel::kRadialTangential: {
      const double k1 = d[0], k2 = d[1], p1 = d[2], p2 = d[3];
      const double r2 = x * x + y * y;
      const double radial = 1.0 + r2 * (k1 + r2 * k2);
      if (J_xd_xy != nullptr) {
        const double dradial_dr2 = k1 + 2.0 * k2 * r2;
        (*J_xd_xy)(0, 0) = radial + 2.0 * x * x * dradial_dr2 + 2.0 * p1 * y + 6.0 * p2 * x;
        (*J_xd_xy)(0, 1) = 2.0 * x * y * dradial_dr2 + 2.0 * p1 * x + 2.0 * p2 * y;
        (*J_xd_xy)(1, 0) = 2.0 * x * y * dradial_dr2 + 2.0 * p1 * x + 2.0 * p2 * y;
        (*J_xd_xy)(1, 1) = radial + 2.0 * y * y * dradial_dr2 + 6.0 * p1 * y + 2.0 * p2 * x;
      }
      return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
              y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
    }
    case DistortionModel::kEquidistant: {
      // (x_d, y_d) = s(r) (x, y) with s = theta_d(atan r) / r.
      const double r = std::hypot(x, y);
      double s = 0.0;
      double ds_dr_over_r = 0.0;
      if (r < kSmallRadius) {
        // theta_d ~ r + (k1 - 1/3) r^3  =>  s ~ 1 + (k1 - 1/3) r^2.
        s = 1.0 + (d[0] - 1.0 / 3.0) * r * r;
        ds_dr_over_r = 2.0 * (d[0] - 1.0 / 3.0);
      } else {
        const double theta = std::atan(r);
        double dthetad_dtheta = 0.0;
        const double theta_d = equidistantThetaD(theta, &dthetad_dtheta);
        s = theta_d / r;
        const double ds_dr = (dthetad_dtheta / (1.0 + r * r) * r - theta_d) / (r * r);
        ds_dr_over_r = ds_dr / r;
      }
      if (J_xd_xy != nullptr) {
        *J_xd_xy = s * Eigen::Matrix2d::Identity() + ds_dr_over_r * xy * xy.transpose();
      }
      return s * xy;
    }
  }
  return xy;
}

std::optional<Eigen::Vector2d> CameraModel::undistort(const Eigen::Vector2d& xy_distorted) const {
  if (!xy_distorted.allFinite()) return std::nullopt;
  switch (intrinsics_.model) {
    case DistortionModel::kNone:
      return xy_distorted;
    case DistortionModel::kEquidistant: {
      const double theta_d = xy_distorted.norm();
      if (theta_d < kSmallRadius * kSmallRadius) return xy_distorted;
      const auto theta = equidistantTheta(theta_d);
      if (!theta || *theta >= 0.5 * kPi - 1e-9) return std::nullopt;
      return xy_distorted * (std::tan(*theta) / theta_d);
    }
    case DistortionModel::kRadialTangential: {
      // Newton on f(x) = d(x) - x_d, halving a step that does not reduce |f|.
      Eigen::Vector2d xy = xy_distorted;
      Eigen::Matrix2d J;
      Eigen::Vector2d residual = distort(xy, &J) - xy_distorted;
      for (int i = 0; i < kMaxNewtonIterations; ++i) {
        if (residual.lpNorm<Eigen::Infinity>() < 1e-3 * tolerance_normalized_) break;
        const Eigen::Vector2d step = J.partialPivLu().solve(residual);
        if (!step.allFinite()) return std::nullopt;
        double scale = 1.0;
        bool improved = false;
        for (int halving = 0; halving < 20 && !improved; ++halving, scale *= 0.5) {
          const Eigen::Vector2d candidate = xy - scale * step;
          Eigen::Matrix2d J_candidate;
          const Eigen::Vector2d r_candidate = distort(candidate, &J_candidate) - xy_distorted;
          if (r_candidate.lpNorm<Eigen::Infinity>() < residual.lpNorm<Eigen::Infinity>()) {
            xy = candidate;
            J = J_candidate;
            residual = r_candidate;
            improved = true;
          }
        }
        if (!improved) break;  // at the floating-point floor
      }
      if (residual.lpNorm<Eigen::Infinity>() > tolerance_normalized_) return std::nullopt;
      return xy;
    }
  }
  return std::nullopt;
}

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d& p_cam) const {
  if (!p_cam.allFinite()) return std::nullopt;
  if (intrinsics_.model == DistortionModel::kEquidistant) {
    const double r = std::hypot(p_cam.x(), p_cam.y());
    const double theta = std::atan2(r, p_cam.z());
    if (r == 0.0) {
      if (p_cam.z() <= 0.0) return std::nullopt;
      return Eigen::Vector2d(intrinsics_.cx, intrinsics_.cy);
    }
    if (theta >= kPi) return std::nullopt;
    const double theta_d = equidistantThetaD(theta, nullptr);
    const Eigen::Vector2d xy_d = theta_d / r * p_cam.head<2>();
    return Eigen::Vector2d(intrinsics_.fx * xy_d.x() + intrinsics_.cx,
                           intrinsics_.fy * xy_d.y() + intrinsics_.cy);
  }
  if (!(p_cam.z() > 0.0)) return std::nullopt;
  return normalizedToPixel(p_cam.head<2>() / p_cam.z());
}

Eigen::Vector2d CameraModel::normalizedToPixel(const Eigen::Vector2d& xy) const {
  const Eigen::Vector2d xy_d = distort(xy);
  return {intrinsics_.fx * xy_d.x() + intrinsics_.cx, intrinsics_.fy * xy_d.y() + intrinsics_.cy};
}

std::optional<Eigen::Vector2d> CameraModel::pixelToNormalized(const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d xy_d((uv.x() - intrinsics_.cx) / intrinsics_.fx,
                             (uv.y() - intrinsics_.cy) / intrinsics_.fy);
  return undistort(xy_d);
}

std::optional<Eigen::Vector3d> CameraModel::unproject(const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d xy_d((uv.x() - intrinsics_.cx) / intrinsics_.fx,
                             (uv.y() - intrinsics_.cy) / intrinsics_.fy);
  if (intrinsics_.model == DistortionModel::kEquidistant) {
    if (!xy_d.allFinite()) return std::nullopt;
    const double theta_d = xy_d.norm();
    if (theta_d == 0.0) return Eigen::Vector3d::UnitZ();
    const auto theta = equidistantTheta(theta_d);
    if (!theta) return std::nullopt;
    const Eigen::Vector2d dir = xy_d / theta_d;
    return Eigen::Vector3d(std::sin(*theta) * dir.x(), std::sin(*theta) * dir.y(),
                           std::cos(*theta));
  }
  const auto xy = undistort(xy_d);
  if (!xy) return std::nullopt;
  return Eigen::Vector3d(xy->x(), xy->y(), 1.0).normalized();
}

bool CameraModel::inImage(const Eigen::Vector2d& uv, double border_px) const {
  return uv.x() >= border_px && uv.y() >= border_px &&
         uv.x() <= intrinsics_.width - 1 - border_px &&
         uv.y() <= intrinsics_.height - 1 - border_px;
}

}  // namespace walkvio::vision
