#include "walkvio/legs/joint_smoothing.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <vector>

namespace walkvio::legs {

std::optional<SmoothedJoints> smoothJointPositions(const std::deque<JointState>& samples,
                                                   TimeNs t_ns, TimeNs half_window_ns,
                                                   TimeNs max_gap_ns, int min_samples) {
  if (half_window_ns <= 0 || samples.empty()) return std::nullopt;
  const auto first = std::lower_bound(
      samples.begin(), samples.end(), t_ns - half_window_ns,
      [](const JointState& s, TimeNs t) { return s.t_ns < t; });
  const auto last = std::upper_bound(
      first, samples.end(), t_ns + half_window_ns,
      [](TimeNs t, const JointState& s) { return t < s.t_ns; });
  const auto n = static_cast<int>(last - first);
  if (n < std::max(min_samples, 3)) return std::nullopt;
  if (first->t_ns > t_ns - half_window_ns / 2 || (last - 1)->t_ns < t_ns + half_window_ns / 2) {
    return std::nullopt;
  }
  const Eigen::Index size = first->position_rad.size();
  Eigen::MatrixXd A(n, 3);
  for (auto it = first; it != last; ++it) {
    if (it->position_rad.size() != size) return std::nullopt;
    if (it != first && it->t_ns - (it - 1)->t_ns > max_gap_ns) return std::nullopt;
    const double tau = static_cast<double>(it->t_ns - t_ns) / static_cast<double>(half_window_ns);
    A.row(it - first) << 1.0, tau, tau * tau;
  }
  const Eigen::LDLT<Eigen::Matrix3d> normal(A.transpose() * A);
  if (normal.info() != Eigen::Success || !normal.isPositive() ||
      normal.vectorD().minCoeff() < 1e-9 * normal.vectorD().maxCoeff()) {
    return std::nullopt;
  }
  const Eigen::VectorXd w = A * normal.solve(Eigen::Vector3d::UnitX());
  SmoothedJoints out;
  out.position_rad = Eigen::VectorXd::Zero(size);
  for (auto it = first; it != last; ++it) out.position_rad += w(it - first) * it->position_rad;
  out.noise_scale = w.norm();
  return out;
}

}  // namespace walkvio::legs
