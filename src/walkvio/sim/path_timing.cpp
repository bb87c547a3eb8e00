#include "walkvio/sim/path_timing.hpp"

#include <cmath>

#include "walkvio/core/errors.hpp"

namespace walkvio::sim {

PathTiming::PathTiming(double speed_m_s, double stand_s, double ramp_s)
    : speed_m_s_(speed_m_s), stand_s_(stand_s), ramp_s_(ramp_s) {
  if (!(speed_m_s >= 0.0) || !(stand_s >= 0.0) || !(ramp_s >= 0.0) || !std::isfinite(speed_m_s) ||
      !std::isfinite(stand_s) || !std::isfinite(ramp_s)) {
    throw InvalidArgument("path timing: speed, stand and ramp durations must be >= 0 and finite");
  }
}

Jet PathTiming::arcLength(double t_s) const {
  const double t = t_s - stand_s_;
  if (t <= 0.0) return {};
  if (t < ramp_s_) {
    const double u = t / ramp_s_;
    const Smootherstep s = smootherstep(u);
    const double integral = u * u * u * u * (2.5 - 3.0 * u + u * u);
    return {speed_m_s_ * ramp_s_ * integral, speed_m_s_ * s.s, speed_m_s_ * s.ds / ramp_s_};
  }
  return {speed_m_s_ * (t - 0.5 * ramp_s_), speed_m_s_, 0.0};
}

Jet PathTiming::speed(double t_s) const {
  const double t = t_s - stand_s_;
  if (t <= 0.0) return {};
  if (t < ramp_s_) {
    const double u = t / ramp_s_;
    const Smootherstep s = smootherstep(u);
    return {speed_m_s_ * s.s, speed_m_s_ * s.ds / ramp_s_,
            speed_m_s_ * s.dds / (ramp_s_ * ramp_s_)};
  }
  return {speed_m_s_, 0.0, 0.0};
}

}  // namespace walkvio::sim
