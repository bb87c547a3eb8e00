#pragma once
// A walking-motion profile: the data that makes "small" (Champ-like) and "large" (NMPC-like)
// motion differ. Filled from config/sim/motion_<name>.yaml by
// walkvio::sim::loadMotionProfile; the generator has no branch on the profile's name.
//
// Body wobble, with gait phase phi (2 pi per stride, 0 at pair LF+RH liftoff), phi_td the
// touchdown phase 2 pi swing/stride, x = phi - phi_td, envelope e(t) = speed(t) / cruise speed:
//   roll  = e A_roll  sin(x)          pitch = e A_pitch sin(2x)       yaw   = e A_yaw   sin(x)
//   sway  = e A_sway  cos(x)          surge = e A_surge sin(2x)       heave = -e A_heave cos(2x -
//   0.6)
// (sway/surge/heave along the path's left normal, tangent and world z). Each A is redrawn per
// stride as A (1 + amplitude_jitter n), n ~ N(0,1) clamped to +-2, and blended C2 across strides.
// Touchdown shock of a diagonal pair, t' = t - t_td >= 0:
//   g(t') = exp(-t'/shock_decay_s) sin(2 pi f t') (1 - exp(-4 pi f t'))^2
// added to the body position (world z, plus +-25 % horizontally) scaled so that |g''| peaks at
// shock_accel_m_s2, and to roll/pitch scaled so that |g'| peaks at shock_angular_rate_rad_s.

#include <array>
#include <string>

namespace walkvio::sim {

struct MotionProfile {
  std::string name;

  // Gait (trot: diagonal pairs LF+RH and RF+LH, half a stride apart).
  double stance_s = 0.30;        ///< stance duration of each leg per stride
  double swing_s = 0.25;         ///< swing duration; stride = stance + swing, swing < stance
  double swing_height_m = 0.06;  ///< apex of the Bezier swing curve above the foothold
  double timing_jitter = 0.0;    ///< 1-sigma relative change of each stride's duration

  // Stance geometry.
  double base_height_m = 0.50;         ///< URDF base origin above the ground when standing
  double foot_forward_offset_m = 0.0;  ///< nominal feet moved outward along x (front +, hind -)
  double foot_lateral_offset_m = 0.0;  ///< nominal feet moved outward along y (left +, right -)
  /// Sign of the knee (third) joint angle per leg LF RF LH RH; picks the IK branch.
  std::array<int, 4> knee_angle_signs{-1, -1, 1, 1};
  double load_ramp_s = 0.02;  ///< foot load ramps after touchdown and before liftoff

  // Body wobble amplitudes (see above).
  double roll_amplitude_rad = 0.0;
  double pitch_amplitude_rad = 0.0;
  double yaw_amplitude_rad = 0.0;
  double heave_amplitude_m = 0.0;
  double sway_amplitude_m = 0.0;
  double surge_amplitude_m = 0.0;
  double amplitude_jitter = 0.0;  ///< 1-sigma relative change of each amplitude per stride

  // Touchdown shocks.
  double shock_accel_m_s2 = 0.0;          ///< peak vertical acceleration of one shock
  double shock_angular_rate_rad_s = 0.0;  ///< peak roll/pitch rate of one shock
  double shock_frequency_hz = 30.0;       ///< ringing frequency
  double shock_decay_s = 0.025;           ///< decay time constant
  double shock_jitter = 0.0;              ///< 1-sigma relative change of each shock's amplitude

  double mass_kg = 50.0;  ///< robot mass for the foot forces

  double strideS() const { return stance_s + swing_s; }
};

/// Throws walkvio::InvalidArgument naming the first field out of range (non-positive durations,
/// swing not shorter than stance, negative amplitudes or jitters, knee signs other than +-1).
void validateMotionProfile(const MotionProfile& profile);

}  // namespace walkvio::sim
