#pragma once
// The paper's three systems plus a camera-less one, as presets applied to a Config:
//   vio           stereo-inertial (VINS-Fusion baseline)
//   vio-leg       + leg kinematic factors with a fixed weight (the paper's second baseline)
//   walk-vio      + leg factors weighted by Gamma from the walking motion (the paper's method)
//   leg-inertial  IMU and leg factors only; images are ignored or absent

#include <string>

#include "walkvio/odometry/config.hpp"

namespace walkvio::odometry {

enum class RunMode { kVio, kVioLeg, kWalkVio, kLegInertial };
std::string toString(RunMode mode);
/// "vio", "vio-leg", "walk-vio", "leg-inertial"; throws InvalidArgument otherwise.
RunMode runModeFromString(const std::string& name);
/// The modes that use leg data.
inline bool usesLegs(RunMode mode) { return mode != RunMode::kVio; }
/// The modes that use the cameras.
inline bool usesCameras(RunMode mode) { return mode != RunMode::kLegInertial; }

/// The mode's switches on `config`: leg factors on (all but vio), their weight adaptive
/// (walk-vio only), vision off (leg-inertial). Every other setting is left as it is.
void applyMode(RunMode mode, Config& config);

}  // namespace walkvio::odometry
