#include "walkvio/odometry/mode.hpp"

#include "walkvio/core/errors.hpp"

namespace walkvio::odometry {

std::string toString(RunMode mode) {
  switch (mode) {
    case RunMode::kVio:
      return "vio";
    case RunMode::kVioLeg:
      return "vio-leg";
    case RunMode::kWalkVio:
      return "walk-vio";
    case RunMode::kLegInertial:
      return "leg-inertial";
  }
  return "unknown";
}

RunMode runModeFromString(const std::string& name) {
  for (const RunMode m :
       {RunMode::kVio, RunMode::kVioLeg, RunMode::kWalkVio, RunMode::kLegInertial}) {
    if (toString(m) == name) return m;
  }
  throw InvalidArgument("unknown mode '" + name + "' (vio, vio-leg, walk-vio, leg-inertial)");
}

void applyMode(RunMode mode, Config& config) {
  config.estimator.legs.enabled = usesLegs(mode);
  config.estimator.legs.adaptive = mode == RunMode::kWalkVio;
  config.estimator.use_vision = usesCameras(mode);
}

}  // namespace walkvio::odometry
