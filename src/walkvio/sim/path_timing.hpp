#pragma once
// Arc length along the path over time: standing still for stand_s, a quintic smootherstep speed
// ramp over ramp_s, then the commanded speed V:
//
//   t < t0:            s = 0
//   t0 <= t < t0 + Tr: s = V Tr IS(tau),  ds/dt = V S(tau),  tau = (t - t0) / Tr
//   t >= t0 + Tr:      s = V (Tr / 2 + t - t0 - Tr)
//
// with S(u) = 10u^3 - 15u^4 + 6u^5 and IS its integral. Speed is C2 in time (its derivative, the
// path acceleration, is continuous and so is the jerk).

#include "walkvio/sim/body_motion_jet.hpp"

namespace walkvio::sim {

class PathTiming {
 public:
  /// Throws walkvio::InvalidArgument for a negative speed or duration.
  PathTiming(double speed_m_s, double stand_s, double ramp_s);

  /// s(t) [m] with ds/dt, d2s/dt2.
  Jet arcLength(double t_s) const;
  /// ds/dt(t) [m/s] with its first two time derivatives.
  Jet speed(double t_s) const;

  double cruiseSpeedMS() const { return speed_m_s_; }

 private:
  double speed_m_s_;
  double stand_s_;
  double ramp_s_;
};

}  // namespace walkvio::sim
