#include "walkvio/eval/relative_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "walkvio/core/math.hpp"
#include "walkvio/core/so3.hpp"

namespace walkvio::eval {

std::vector<double> distancesFromStart(const std::vector<Eigen::Vector3d>& positions) {
  std::vector<double> d;
  d.reserve(positions.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (i > 0) {
      const Eigen::Vector3d step = positions[i] - positions[i - 1];
      sum += std::sqrt(step.x() * step.x() + step.y() * step.y() + step.z() * step.z());
    }
    d.push_back(sum);
  }
  return d;
}

double truncateTo2Decimals(double value) {
  const double factor = 100.0;
  return std::trunc(value * factor) / factor;
}

std::vector<std::size_t> comparisonIndices(const std::vector<double>& distances, double length,
                                           double max_dist_diff) {
  std::vector<std::size_t> comparisons;
  const auto begin = distances.begin();
  const auto end = distances.end();
  for (std::size_t idx = 0; idx < distances.size(); ++idx) {
    const double target = distances[idx] + length;
    // Distances never decrease, so |d_i - target| is smallest next to the first d_i >= target.
    // Among equal errors the earliest index wins.
    const auto above = std::lower_bound(begin + static_cast<std::ptrdiff_t>(idx), end, target);
    std::size_t best = distances.size();
    double best_error = max_dist_diff;
    if (above != begin + static_cast<std::ptrdiff_t>(idx)) {
      const double below_value = *(above - 1);
      const auto first_below =
          std::lower_bound(begin + static_cast<std::ptrdiff_t>(idx), above, below_value);
      const double error = std::abs(below_value - target);
      if (error < best_error) {
        best_error = error;
        best = static_cast<std::size_t>(first_below - begin);
      }
    }
    if (above != end) {
      const double error = std::abs(*above - target);
      if (error < best_error) {
        best_error = error;
        best = static_cast<std::size_t>(above - begin);
      }
    }
    if (best != distances.size()) comparisons.push_back(best);
  }
  return comparisons;
}

namespace {

/// z-y-x Euler angles of R (yaw about z first): returns (yaw, pitch, roll) [rad].
Eigen::Vector3d yawPitchRoll(const Eigen::Matrix3d& M) {
  constexpr double kEps = std::numeric_limits<double>::epsilon() * 4.0;
  const double cy = std::sqrt(M(0, 0) * M(0, 0) + M(1, 0) * M(1, 0));
  if (cy > kEps) {
    return {std::atan2(M(1, 0), M(0, 0)), std::atan2(-M(2, 0), cy), std::atan2(M(2, 1), M(2, 2))};
  }
  return {0.0, std::atan2(-M(2, 0), cy), std::atan2(-M(1, 2), M(1, 1))};
}

}  // namespace

RelativeErrors computeRelativeErrors(const std::vector<Eigen::Vector3d>& p_est,
                                     const std::vector<Eigen::Matrix3d>& R_est,
                                     const std::vector<Eigen::Vector3d>& p_gt,
                                     const std::vector<Eigen::Matrix3d>& R_gt,
                                     const std::vector<double>& gt_distances, double length,
                                     double scale, double max_dist_diff) {
  RelativeErrors out;
  out.distance_m = length;
  if (length <= 0.0) return out;
  if (max_dist_diff < 0.0) max_dist_diff = 0.2 * length;
  const std::vector<std::size_t> comparisons =
      comparisonIndices(gt_distances, length, max_dist_diff);
  if (comparisons.size() < 2) return out;

  constexpr double kRadToDeg = 180.0 / kPi;
  for (std::size_t i = 0; i < comparisons.size(); ++i) {
    const std::size_t j = comparisons[i];
    // Estimate and ground-truth motion from i to j, expressed in frame i.
    const Eigen::Matrix3d R_est_ij = R_est[i].transpose() * R_est[j];
    const Eigen::Vector3d t_est_ij = scale * (R_est[i].transpose() * (p_est[j] - p_est[i]));
    const Eigen::Matrix3d R_gt_ij = R_gt[i].transpose() * R_gt[j];
    const Eigen::Vector3d t_gt_ij = R_gt[i].transpose() * (p_gt[j] - p_gt[i]);
    // E_j = T_gt_ij^-1 T_est_ij, then rotated into the world by the estimate's R_j.
    const Eigen::Matrix3d R_err_j = R_gt_ij.transpose() * R_est_ij;
    const Eigen::Vector3d t_err_j = R_gt_ij.transpose() * (t_est_ij - t_gt_ij);
    const Eigen::Matrix3d R_err = R_est[j] * R_err_j * R_est[j].transpose();
    const Eigen::Vector3d t_err = R_est[j] * t_err_j;

    const double tn = t_err.norm();
    const Eigen::Vector3d ypr = yawPitchRoll(R_err);
    const double angle_deg = so3::angleFromTrace(R_err) * kRadToDeg;
    out.trans_m.push_back(tn);
    out.trans_perc.push_back(tn / length * 100.0);
    out.yaw_deg.push_back(std::abs(ypr.x()) * kRadToDeg);
    out.gravity_deg.push_back(std::sqrt(ypr.y() * ypr.y() + ypr.z() * ypr.z()) * kRadToDeg);
    out.rot_deg.push_back(angle_deg);
    out.rot_deg_per_m.push_back(angle_deg / length);
  }
  return out;
}

}  // namespace walkvio::eval
