#include "walkvio/sim/slip.hpp"

#include <cmath>

#include "walkvio/core/errors.hpp"
#include "walkvio/sim/body_motion_jet.hpp"

namespace walkvio::sim {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;
// A slip keeps this far from touchdown and liftoff [s].
constexpr double kSlipMarginS = 0.02;
}  // namespace

void validateSlipConfig(const SlipConfig& c) {
  if (!(c.rate_hz >= 0.0) || !std::isfinite(c.rate_hz)) {
    throw InvalidArgument("slip: rate_hz must be >= 0");
  }
  if (!(c.distance_m >= 0.0) || !std::isfinite(c.distance_m)) {
    throw InvalidArgument("slip: distance_m must be >= 0");
  }
  if (!(c.duration_s > 0.0) || !std::isfinite(c.duration_s)) {
    throw InvalidArgument("slip: duration_s must be > 0");
  }
}

std::optional<SlipEvent> drawSlip(const SlipConfig& c, double touchdown_s, double liftoff_s,
                                  Rng& rng) {
  const double u_happens = rng.uniform();
  const double u_start = rng.uniform();
  const double u_distance = rng.uniform();
  const double u_direction = rng.uniform();
  if (!c.enabled) return std::nullopt;
  const double stance = liftoff_s - touchdown_s;
  const double window = stance - c.duration_s - 2.0 * kSlipMarginS;
  if (!std::isfinite(stance) || window <= 0.0) return std::nullopt;
  if (u_happens >= 1.0 - std::exp(-c.rate_hz * stance)) return std::nullopt;
  SlipEvent e;
  e.start_s = touchdown_s + kSlipMarginS + u_start * window;
  e.duration_s = c.duration_s;
  const double distance = c.distance_m * (0.5 + u_distance);
  const double angle = kTwoPi * u_direction;
  e.displacement_world_m = distance * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
  return e;
}

Eigen::Vector3d slipDisplacement(const SlipEvent& slip, double t_s,
                                 Eigen::Vector3d* velocity_world_m_s) {
  const Smootherstep s = smootherstep((t_s - slip.start_s) / slip.duration_s);
  if (velocity_world_m_s) *velocity_world_m_s = s.ds / slip.duration_s * slip.displacement_world_m;
  return s.s * slip.displacement_world_m;
}

}  // namespace walkvio::sim
