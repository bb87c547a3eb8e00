#pragma once
// Quasi-static ground reaction forces: the total force that accelerates the body,
//   F_world = m (a_world - g_world),   g_world = (0, 0, -9.81) m/s^2,
// is shared by the stance feet in proportion to load weights that ramp smoothly (quintic
// smootherstep over load_ramp_s) from 0 at touchdown to 1 and back to 0 at liftoff:
//   F_i = w_i F_world / sum_j w_j,   w_i = S((t - t_td) / r) S((t_lo - t) / r),
// and reported in the body frame, F_i_body = R_world_body^T F_i.

#include <Eigen/Core>
#include <array>

#include "walkvio/core/types.hpp"
#include "walkvio/sim/gait.hpp"

namespace walkvio::sim {

constexpr double kGravityMS2 = 9.81;

/// Load weight in [0, 1] of a foot in `stance` at t (0 outside the stance). The ramp is shortened
/// to a third of the stance for short stances.
double stanceLoadWeight(const StanceInterval& stance, double t_s, double load_ramp_s);

/// Splits m (a - g) over the feet by their weights; equal shares when all weights vanish.
std::array<Eigen::Vector3d, kNumLegs> splitBodyForce(const Eigen::Vector3d& a_world_m_s2,
                                                     double mass_kg,
                                                     const std::array<double, kNumLegs>& weights);

}  // namespace walkvio::sim
