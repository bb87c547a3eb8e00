#include "walkvio/legs/joint_smoothing.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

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
  if (last - first < std::max(min_samples, 3)) return std::nullopt;
  if (first->t_ns > t_ns - half_window_ns / 2 || (last - 1)->t_ns < t_ns + half_window_ns / 2) {
    return std::nullopt;
  }
  const auto row = [&](const JointState& s) {
    const double tau = static_cast<double>(s.t_ns - t_ns) / static_cast<double>(half_window_ns);
    return Eigen::Vector3d(1.0, tau, tau * tau);
  };
  const Eigen::Index size = first->position_rad.size();
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();  // A^T A
  for (auto it = first; it != last; ++it) {
    if (it->position_rad.size() != size) return std::nullopt;
    if (it != first && it->t_ns - (it - 1)->t_ns > max_gap_ns) return std::nullopt;
    const Eigen::Vector3d a = row(*it);
    normal += a * a.transpose();
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() ||
      ldlt.vectorD().minCoeff() < 1e-9 * ldlt.vectorD().maxCoeff()) {
    return std::nullopt;
  }
  // w_k = a_k^T (A^T A)^-1 e_0
  const Eigen::Vector3d c = ldlt.solve(Eigen::Vector3d::UnitX());
  SmoothedJoints out;
  out.position_rad = Eigen::VectorXd::Zero(size);
  double sum_w2 = 0.0;
  for (auto it = first; it != last; ++it) {
    const double w = row(*it).dot(c);
    out.position_rad += w * it->position_rad;
    sum_w2 += w * w;
  }
  out.noise_scale = std::sqrt(sum_w2);
  return out;
}

}  // namespace walkvio::legs
