#include "walkvio/legs/detail/leg_ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace walkvio::legs::detail {
namespace {

constexpr int kMaxIterations = 200;
constexpr double kLambdaInitial = 1e-3;
constexpr double kLambdaMin = 1e-15;
constexpr double kLambdaMax = 1e8;
// Largest joint step per iteration [rad]: keeps the solver in the seed's basin instead of jumping
// to another branch (hip flipped) that may end against a joint limit.
constexpr double kMaxStep_rad = 0.25;
// Floor of the Marquardt scaling so a joint that does not move the foot still gets damped [m^2].
constexpr double kScaleFloor = 1e-9;
constexpr double kRestartOffset_rad = 0.3;

Eigen::Vector3d clampToLimits(const Eigen::Vector3d& q,
                              const std::array<std::pair<double, double>, 3>& limits) {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) out(i) = std::clamp(q(i), limits[i].first, limits[i].second);
  return out;
}

std::optional<Eigen::Vector3d> levenbergMarquardt(
    const JointChain& chain, const Eigen::Vector3d& x_tip, const Eigen::Vector3d& target_r,
    const Eigen::Vector3d& seed, const std::array<std::pair<double, double>, 3>& limits) {
  Eigen::Vector3d q = clampToLimits(seed, limits);
  Eigen::Matrix3d J;
  Eigen::Vector3d e = target_r - chain.pointJacobian(q.data(), x_tip, J);
  double cost = e.squaredNorm();
  double lambda = kLambdaInitial;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    if (std::sqrt(cost) <= kIkTolerance_m) return q;
    const Eigen::Matrix3d JtJ = J.transpose() * J;
    const Eigen::Vector3d Jte = J.transpose() * e;
    const Eigen::Vector3d scale = JtJ.diagonal().cwiseMax(kScaleFloor);
    bool accepted = false;
    while (!accepted && lambda <= kLambdaMax) {
      Eigen::Matrix3d A = JtJ;
      A.diagonal() += lambda * scale;
      Eigen::Vector3d dq = A.ldlt().solve(Jte);
      const double step = dq.norm();
      if (step > kMaxStep_rad) dq *= kMaxStep_rad / step;
      const Eigen::Vector3d q_new = clampToLimits(q + dq, limits);
      const Eigen::Vector3d e_new = target_r - chain.pose(q_new.data()) * x_tip;
      if (e_new.squaredNorm() < cost) {
        q = q_new;
        accepted = true;
        lambda = std::max(lambda * 0.1, kLambdaMin);
      } else {
        lambda *= 10.0;
      }
    }
    if (!accepted) return std::nullopt;  // stalled: unreachable within the limits from this seed
    e = target_r - chain.pointJacobian(q.data(), x_tip, J);
    cost = e.squaredNorm();
  }
  return std::sqrt(cost) <= kIkTolerance_m ? std::optional<Eigen::Vector3d>(q) : std::nullopt;
}

}  // namespace

std::optional<Eigen::Vector3d> solveLegIk(const JointChain& chain, const Eigen::Vector3d& x_tip,
                                          const Eigen::Vector3d& target_r,
                                          const Eigen::Vector3d& seed,
                                          const std::array<std::pair<double, double>, 3>& limits) {
  if (auto q = levenbergMarquardt(chain, x_tip, target_r, seed, limits)) return q;
  // Restarts: a seed next to a singular pose can send the first steps into another basin that
  // ends against a joint limit. Retry from seeds moved by +-kRestartOffset_rad along each joint
  // and keep the solution closest to the seed (the seed's branch).
  std::optional<Eigen::Vector3d> best;
  for (int joint = 0; joint < 3; ++joint) {
    for (const double sign : {1.0, -1.0}) {
      Eigen::Vector3d restart = seed;
      restart(joint) += sign * kRestartOffset_rad;
      const std::optional<Eigen::Vector3d> q =
          levenbergMarquardt(chain, x_tip, target_r, restart, limits);
      if (q && (!best || (*q - seed).squaredNorm() < (*best - seed).squaredNorm())) best = q;
    }
  }
  return best;
}

}  // namespace walkvio::legs::detail
