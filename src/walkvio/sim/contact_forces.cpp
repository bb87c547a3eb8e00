#include "walkvio/sim/contact_forces.hpp"

#include <algorithm>

#include "walkvio/sim/body_motion_jet.hpp"

namespace walkvio::sim {

double stanceLoadWeight(const StanceInterval& stance, double t_s, double load_ramp_s) {
  if (t_s < stance.touchdown_s || t_s >= stance.liftoff_s) return 0.0;
  const double ramp = std::min(load_ramp_s, (stance.liftoff_s - stance.touchdown_s) / 3.0);
  // Infinite ends (standing start, open last stance) give u = inf -> S = 1.
  const double up = smootherstep((t_s - stance.touchdown_s) / ramp).s;
  const double down = smootherstep((stance.liftoff_s - t_s) / ramp).s;
  return up * down;
}

std::array<Eigen::Vector3d, kNumLegs> splitBodyForce(const Eigen::Vector3d& a_world_m_s2,
                                                     double mass_kg,
                                                     const std::array<double, kNumLegs>& weights) {
  const Eigen::Vector3d total = mass_kg * (a_world_m_s2 + Eigen::Vector3d(0.0, 0.0, kGravityMS2));
  double sum = 0.0;
  for (const double w : weights) sum += w;
  std::array<Eigen::Vector3d, kNumLegs> out;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = sum > 0.0 ? Eigen::Vector3d(weights[i] / sum * total)
                       : Eigen::Vector3d(total / static_cast<double>(kNumLegs));
  }
  return out;
}

}  // namespace walkvio::sim
