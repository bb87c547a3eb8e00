#pragma once
// A closed-form test trajectory (in the spirit of GTSAM's Scenario): the body walks a circle of
// radius r at angular rate w with a heave and a roll/pitch wobble, so every derivative is exact.
//   p(t) = (r cos wt, r sin wt, h + A sin(Wt)),  R(t) = Rz(wt + pi/2) Rx(phi sin(Wt)) Ry(th
//   cos(Wt))

#include <cmath>

#include "walkvio/core/math.hpp"
#include "walkvio/core/so3.hpp"
#include "walkvio/core/types.hpp"

namespace walkvio::testing {

struct Scenario {
  double r = 3.8, w = 0.4 / 3.8, h = 0.5, A = 0.01, W = 2.0 * kPi * 1.8, phi = 0.03, th = 0.02;
  double B = 0.0, V = 2.0 * kPi * 0.9;  ///< horizontal sway [m], [rad/s]
  Eigen::Vector3d g_world{0.0, 0.0, -9.81};

  Eigen::Vector3d p(double t) const {
    return Eigen::Vector3d(r * std::cos(w * t), r * std::sin(w * t), h + A * std::sin(W * t)) +
           B * Eigen::Vector3d(std::sin(V * t), std::cos(V * t + 0.3), 0.0);
  }
  Eigen::Vector3d v(double t) const {
    return Eigen::Vector3d(-r * w * std::sin(w * t), r * w * std::cos(w * t),
                           A * W * std::cos(W * t)) +
           B * V * Eigen::Vector3d(std::cos(V * t), -std::sin(V * t + 0.3), 0.0);
  }
  Eigen::Vector3d a(double t) const {
    return Eigen::Vector3d(-r * w * w * std::cos(w * t), -r * w * w * std::sin(w * t),
                           -A * W * W * std::sin(W * t)) -
           B * V * V * Eigen::Vector3d(std::sin(V * t), std::cos(V * t + 0.3), 0.0);
  }
  Eigen::Matrix3d R(double t) const {
    return so3::rotZ(w * t + kPi / 2) * Rx(phi * std::sin(W * t)) * Ry(th * std::cos(W * t));
  }
  /// omega_body = Ry^T Rx^T (da/dt) e_z + Ry^T (db/dt) e_x + (dc/dt) e_y for R = Rz(a) Rx(b) Ry(c).
  Eigen::Vector3d omegaBody(double t) const {
    const double b = phi * std::sin(W * t), c = th * std::cos(W * t);
    const double da = w, db = phi * W * std::cos(W * t), dc = -th * W * std::sin(W * t);
    return Ry(c).transpose() *
               (Rx(b).transpose() * Eigen::Vector3d(0, 0, da) + Eigen::Vector3d(db, 0, 0)) +
           Eigen::Vector3d(0, dc, 0);
  }
  ImuSample imu(TimeNs t_ns) const {
    const double t = nsToSeconds(t_ns);
    ImuSample s;
    s.t_ns = t_ns;
    s.gyro_rad_s = omegaBody(t);
    s.accel_m_s2 = R(t).transpose() * (a(t) - g_world);
    return s;
  }

  static Eigen::Matrix3d Rx(double x) {
    return Eigen::AngleAxisd(x, Eigen::Vector3d::UnitX()).toRotationMatrix();
  }
  static Eigen::Matrix3d Ry(double y) {
    return Eigen::AngleAxisd(y, Eigen::Vector3d::UnitY()).toRotationMatrix();
  }
};

}  // namespace walkvio::testing
