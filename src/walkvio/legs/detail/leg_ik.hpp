#pragma once
// Position inverse kinematics of a 3-joint leg chain (internal to the legs module).
//
// Solves x_r(q) = target_r for q in [lower, upper] by Levenberg-Marquardt with Marquardt scaling:
//   (J^T J + lambda diag(J^T J)) dq = J^T (target_r - x_r(q)),  q <- clamp(q + dq),
// with |dq| capped so the solver stays near the seed's branch, accepting a step only when it
// lowers |e|, shrinking lambda after a success and growing it after a failure. Converged when
// |e| <= kIkTolerance_m. When the run from the seed stalls, six restarts from the seed moved along
// one joint each are tried and the solution closest to the seed is returned.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <utility>

#include "walkvio/legs/detail/joint_chain.hpp"

namespace walkvio::legs::detail {

constexpr double kIkTolerance_m = 1e-12;

/// chain: the leg chain with q_index 0, 1, 2; x_tip: the foot point in the tip frame.
std::optional<Eigen::Vector3d> solveLegIk(const JointChain& chain, const Eigen::Vector3d& x_tip,
                                          const Eigen::Vector3d& target_r,
                                          const Eigen::Vector3d& seed,
                                          const std::array<std::pair<double, double>, 3>& limits);

}  // namespace walkvio::legs::detail
