#pragma once
// Joint angles between two encoder samples a, b (t_a < t <= t_b), for the leg factor's foot
// points at the camera frame stamps. With s = (t - t_a) / h, h = t_b - t_a:
//   with velocities at both ends (cubic Hermite, exact for cubic motion):
//     q(s) = (2s^3 - 3s^2 + 1) q_a + (s^3 - 2s^2 + s) h v_a + (-2s^3 + 3s^2) q_b + (s^3 - s^2) h v_b
//   otherwise linear: q(s) = (1 - s) q_a + s q_b.

#include <Eigen/Core>

#include "walkvio/core/types.hpp"

namespace walkvio::legs {

/// Throws walkvio::InvalidArgument unless t_a < t_b, t in [t_a, t_b] and the sizes agree.
Eigen::VectorXd interpolateJointPositions(const JointState& a, const JointState& b, TimeNs t_ns);

}  // namespace walkvio::legs
