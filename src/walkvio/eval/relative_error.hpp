#pragma once
// Relative (odometry) error over sub-trajectories, as the rpg trajectory evaluation tool computes
// it (Zhang & Scaramuzza 2018, "initial pose" method):
//  - sub-trajectory lengths: pct * (length of the raw ground truth), truncated to 2 decimals,
//    pct = 10, 20, 30, 40, 50 %;
//  - for each matched pose i, the end pose j is the first index >= i whose travelled ground-truth
//    distance (over matched poses) is closest to dist_i + L, accepted when |error| < 0.2 L;
//  - error pose E = R_j (T_gt_ij^-1 T_est_ij) R_j^T (rotation-only conjugation with the estimate's
//    orientation at j; T_est_ij translation scaled by the alignment scale);
//  - reported: |t_E| [m], |t_E| / L * 100 [%], |yaw(E)| and sqrt(pitch^2 + roll^2) (z-y-x Euler)
//  [deg],
//    angle(E) [deg], angle(E) / L [deg/m].
// Reproduced faithfully, including one quirk of the tool: the comparison list skips start poses
// without a valid end pose and is then enumerated densely, so after a skip the start index is the
// position in that list.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace walkvio::eval {

/// Cumulative travelled distance along the positions, starting at 0.
std::vector<double> distancesFromStart(const std::vector<Eigen::Vector3d>& positions);

/// pct * length truncated to 2 decimals (rpg's `truncate`).
double truncateTo2Decimals(double value);

/// The end index of every start index that has one (see the header comment).
std::vector<std::size_t> comparisonIndices(const std::vector<double>& distances, double length,
                                           double max_dist_diff);

struct RelativeErrors {
  double distance_m = 0.0;
  std::vector<double> trans_m;
  std::vector<double> trans_perc;
  std::vector<double> yaw_deg;
  std::vector<double> gravity_deg;
  std::vector<double> rot_deg;
  std::vector<double> rot_deg_per_m;
};

/// Errors are empty when fewer than 2 comparisons exist (as the tool does). max_dist_diff < 0
/// means 0.2 * length.
RelativeErrors computeRelativeErrors(const std::vector<Eigen::Vector3d>& p_est,
                                     const std::vector<Eigen::Matrix3d>& R_est,
                                     const std::vector<Eigen::Vector3d>& p_gt,
                                     const std::vector<Eigen::Matrix3d>& R_gt,
                                     const std::vector<double>& gt_distances, double length,
                                     double scale, double max_dist_diff = -1.0);

}  // namespace walkvio::eval
