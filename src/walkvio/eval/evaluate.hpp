#pragma once
// The whole evaluation of one estimate against ground truth: associate stamps,
// align, absolute errors, relative errors at 10..50 % of the ground-truth length.

#include <string>
#include <vector>

#include "walkvio/core/types.hpp"
#include "walkvio/eval/absolute_error.hpp"
#include "walkvio/eval/alignment.hpp"
#include "walkvio/eval/association.hpp"
#include "walkvio/eval/relative_error.hpp"
#include "walkvio/eval/statistics.hpp"

namespace walkvio::eval {

struct EvalOptions {
  AlignmentType align = AlignmentType::kPosYaw;
  int align_num_frames = -1;  ///< -1: all matched frames
  AssociationOptions association;
  std::vector<double> rel_fractions{0.1, 0.2, 0.3, 0.4, 0.5};  ///< of the ground-truth length
};

struct RelativeErrorSummary {
  RelativeErrors errors;
  Statistics trans_m, trans_perc, yaw_deg, gravity_deg, rot_deg, rot_deg_per_m;
};

struct EvalResult {
  std::size_t n_est = 0;
  std::size_t n_matched = 0;
  double gt_length_m = 0.0;  ///< travelled length of the whole ground truth
  Alignment alignment;
  Statistics ate_trans_m;
  Statistics ate_rot_deg;
  std::vector<RelativeErrorSummary> relative;  ///< one per rel_fraction
  // Matched data for plots: aligned estimate and its ground truth.
  std::vector<TimeNs> t_matched_ns;
  std::vector<Eigen::Vector3d> p_gt_matched;
  AbsoluteErrors absolute;
};

/// Throws walkvio::Error when nothing matches or the alignment is degenerate (with the reason).
EvalResult evaluate(const std::vector<StampedPose>& ground_truth,
                    const std::vector<StampedPose>& estimate, const EvalOptions& options = {});

}  // namespace walkvio::eval
