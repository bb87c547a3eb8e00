#include "walkvio/sim/motion_profile.hpp"

#include <cmath>

#include "walkvio/core/errors.hpp"

namespace walkvio::sim {

namespace {

void require(bool ok, const MotionProfile& p, const char* field, const char* what) {
  if (!ok) {
    throw InvalidArgument("motion profile '" + p.name + "': " + field + " " + what);
  }
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

void validateMotionProfile(const MotionProfile& p) {
  require(finite(p.stance_s) && p.stance_s > 0.0, p, "stance_s", "must be > 0");
  require(finite(p.swing_s) && p.swing_s > 0.0, p, "swing_s", "must be > 0");
  require(p.swing_s < p.stance_s, p, "swing_s", "must be shorter than stance_s (trot support)");
  require(finite(p.swing_height_m) && p.swing_height_m >= 0.0, p, "swing_height_m", "must be >= 0");
  require(finite(p.timing_jitter) && p.timing_jitter >= 0.0 && p.timing_jitter < 0.1, p,
          "timing_jitter", "must be in [0, 0.1)");
  require(finite(p.base_height_m) && p.base_height_m > 0.0, p, "base_height_m", "must be > 0");
  require(finite(p.foot_forward_offset_m), p, "foot_forward_offset_m", "must be finite");
  require(finite(p.foot_lateral_offset_m), p, "foot_lateral_offset_m", "must be finite");
  for (const int s : p.knee_angle_signs) {
    require(s == 1 || s == -1, p, "knee_angle_signs", "must hold +1 or -1 per leg");
  }
  require(finite(p.load_ramp_s) && p.load_ramp_s > 0.0, p, "load_ramp_s", "must be > 0");
  const double amplitudes[] = {p.roll_amplitude_rad, p.pitch_amplitude_rad,     p.yaw_amplitude_rad,
                               p.heave_amplitude_m,  p.sway_amplitude_m,        p.surge_amplitude_m,
                               p.shock_accel_m_s2,   p.shock_angular_rate_rad_s};
  for (const double a : amplitudes) {
    require(finite(a) && a >= 0.0, p, "wobble/shock amplitudes", "must be >= 0");
  }
  require(finite(p.amplitude_jitter) && p.amplitude_jitter >= 0.0 && p.amplitude_jitter < 0.5, p,
          "amplitude_jitter", "must be in [0, 0.5)");
  require(finite(p.shock_jitter) && p.shock_jitter >= 0.0 && p.shock_jitter < 0.5, p,
          "shock_jitter", "must be in [0, 0.5)");
  require(finite(p.shock_frequency_hz) && p.shock_frequency_hz > 0.0, p, "shock_frequency_hz",
          "must be > 0");
  require(finite(p.shock_decay_s) && p.shock_decay_s > 0.0, p, "shock_decay_s", "must be > 0");
  require(finite(p.mass_kg) && p.mass_kg > 0.0, p, "mass_kg", "must be > 0");
}

}  // namespace walkvio::sim
