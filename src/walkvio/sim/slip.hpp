#pragma once
// Optional foot slip: during a walking stance the foot slides on the ground while its contact flag
// stays on. A stance of duration D slips with probability 1 - exp(-rate_hz D) (at most once); the
// slip starts uniformly within the stance, kSlipMarginS away from both ends, and moves the foot by
//   d(t) = delta S((t - t_start) / duration),  |delta| = distance (0.5 + U) in a uniform
// horizontal direction, S the quintic smootherstep (so the foot velocity stays continuous).

#include <Eigen/Core>
#include <optional>

#include "walkvio/sim/rng.hpp"

namespace walkvio::sim {

struct SlipConfig {
  bool enabled = false;
  double rate_hz = 0.1;      ///< expected slips per second of stance, per leg
  double distance_m = 0.03;  ///< mean slide distance
  double duration_s = 0.08;  ///< time the slide takes
};

struct SlipEvent {
  double start_s = 0.0;
  double duration_s = 0.0;
  Eigen::Vector3d displacement_world_m = Eigen::Vector3d::Zero();

  double endS() const { return start_s + duration_s; }
};

/// Throws walkvio::InvalidArgument for a negative rate or distance or a non-positive duration.
void validateSlipConfig(const SlipConfig& config);

/// Draws the slip of a stance [touchdown_s, liftoff_s) (nullopt: no slip, or the stance is too
/// short for one). Consumes a fixed number of draws from rng whatever the outcome.
std::optional<SlipEvent> drawSlip(const SlipConfig& config, double touchdown_s, double liftoff_s,
                                  Rng& rng);

/// Displacement of the foot by `slip` at t [m] and its time derivative [m/s].
Eigen::Vector3d slipDisplacement(const SlipEvent& slip, double t_s,
                                 Eigen::Vector3d* velocity_world_m_s);

}  // namespace walkvio::sim
