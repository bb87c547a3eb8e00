#pragma once
// Joint angles at a camera stamp from the encoder samples around it, beyond the paper: a local
// quadratic least-squares fit instead of interpolating between the two nearest samples, so that
// white encoder noise averages out over the window.
//
// Samples k with |t_k - t| <= h, tau_k = (t_k - t) / h, rows a_k = [1, tau_k, tau_k^2]:
//   q_hat(t) = e_0^T (A^T A)^-1 A^T Q = sum_k w_k q_k,   w = A (A^T A)^-1 e_0
// (the same weights for every joint). With independent sample noise sigma, q_hat has noise
// sigma sqrt(sum_k w_k^2): sigma / 2.2 for 11 samples (400 Hz, h = 12.5 ms). Exact for
// motion up to quadratic over the window; the fit's bias for a cubic term c3 tau^3 is zero at the
// centre of a symmetric window.

#include <Eigen/Core>
#include <deque>
#include <optional>

#include "walkvio/core/types.hpp"

namespace walkvio::legs {

struct SmoothedJoints {
  Eigen::VectorXd position_rad;
  double noise_scale = 1.0;  ///< sqrt(sum w_k^2): the fit's noise over one sample's
};

/// The fit at t over `samples` (sorted by time). nullopt unless at least `min_samples` samples lie
/// within [t - h, t + h], the first at or before t - h / 2 and the last at or after t + h / 2, no
/// two consecutive ones more than max_gap_ns apart, and all of the same size.
std::optional<SmoothedJoints> smoothJointPositions(const std::deque<JointState>& samples,
                                                   TimeNs t_ns, TimeNs half_window_ns,
                                                   TimeNs max_gap_ns, int min_samples = 5);

}  // namespace walkvio::legs
