#pragma once
// Walking-motion profile YAML (config/sim/motion_<name>.yaml) -> walkvio::sim::MotionProfile.
//
// Layout (every key required; angles in degrees in the file, radians in the struct):
//   name: text
//   gait:   {stance_s, swing_s, swing_height_m, timing_jitter}
//   stance: {base_height_m, foot_forward_offset_m, foot_lateral_offset_m,
//            knee_angle_signs: [LF, RF, LH, RH] (+1 / -1), load_ramp_s}
//   wobble: {roll_amplitude_deg, pitch_amplitude_deg, yaw_amplitude_deg, heave_amplitude_m,
//            sway_amplitude_m, surge_amplitude_m, amplitude_jitter}
//   shock:  {accel_m_s2, angular_rate_deg_s, frequency_hz, decay_s, jitter}
//   mass_kg: number

#include <string>

#include "walkvio/sim/motion_profile.hpp"

namespace walkvio::sim {

/// Reads a motion profile. Throws walkvio::ParseError (unreadable file, YAML syntax with the line)
/// or walkvio::ConfigError naming the file and the dotted key (unknown, missing or ill-typed key,
/// a value out of range such as a negative duration or a swing not shorter than the stance).
sim::MotionProfile loadMotionProfile(const std::string& path);

/// The same from YAML text; `name` stands for the file in error messages.
sim::MotionProfile parseMotionProfile(const std::string& yaml_text, const std::string& name);

}  // namespace walkvio::sim
