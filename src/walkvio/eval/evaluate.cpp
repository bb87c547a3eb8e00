#include "walkvio/eval/evaluate.hpp"

#include "walkvio/core/errors.hpp"

namespace walkvio::eval {

namespace {

RelativeErrorSummary summarize(RelativeErrors errors) {
  RelativeErrorSummary s;
  s.trans_m = computeStatistics(errors.trans_m);
  s.trans_perc = computeStatistics(errors.trans_perc);
  s.yaw_deg = computeStatistics(errors.yaw_deg);
  s.gravity_deg = computeStatistics(errors.gravity_deg);
  s.rot_deg = computeStatistics(errors.rot_deg);
  s.rot_deg_per_m = computeStatistics(errors.rot_deg_per_m);
  s.errors = std::move(errors);
  return s;
}

}  // namespace

EvalResult evaluate(const std::vector<StampedPose>& ground_truth,
                    const std::vector<StampedPose>& estimate, const EvalOptions& options) {
  EvalResult result;
  result.n_est = estimate.size();

  std::vector<TimeNs> t_est, t_gt;
  std::vector<Eigen::Vector3d> p_gt_raw;
  t_est.reserve(estimate.size());
  t_gt.reserve(ground_truth.size());
  p_gt_raw.reserve(ground_truth.size());
  for (const StampedPose& s : estimate) t_est.push_back(s.t_ns);
  for (const StampedPose& s : ground_truth) {
    t_gt.push_back(s.t_ns);
    p_gt_raw.push_back(s.T_world_body.translation());
  }
  const std::vector<double> raw_distances = distancesFromStart(p_gt_raw);
  result.gt_length_m = raw_distances.empty() ? 0.0 : raw_distances.back();

  const auto matches = associate(t_est, t_gt, options.association);
  result.n_matched = matches.size();
  if (matches.empty()) {
    throw Error("no estimate pose matches a ground-truth stamp within " +
                std::to_string(nsToSeconds(options.association.max_dt_ns)) +
                " s (check the time base and --offset)");
  }

  std::vector<Eigen::Vector3d> p_est, p_gt;
  std::vector<Eigen::Matrix3d> R_est, R_gt;
  for (const auto& [i_est, i_gt] : matches) {
    p_est.push_back(estimate[i_est].T_world_body.translation());
    R_est.push_back(estimate[i_est].T_world_body.rotation());
    p_gt.push_back(ground_truth[i_gt].T_world_body.translation());
    R_gt.push_back(ground_truth[i_gt].T_world_body.rotation());
    result.t_matched_ns.push_back(ground_truth[i_gt].t_ns);
  }

  const AlignmentResult aligned =
      alignTrajectory(p_est, R_est, p_gt, R_gt, options.align, options.align_num_frames);
  if (!aligned.ok) throw Error("alignment " + toString(options.align) + ": " + aligned.message);
  result.alignment = aligned.alignment;

  result.absolute = computeAbsoluteErrors(p_est, R_est, p_gt, R_gt, result.alignment);
  result.ate_trans_m = computeStatistics(result.absolute.trans_m);
  result.ate_rot_deg = computeStatistics(result.absolute.rot_deg);

  // Relative errors use the unaligned estimate (they are invariant to it) with the alignment scale.
  const std::vector<double> matched_distances = distancesFromStart(p_gt);
  for (const double fraction : options.rel_fractions) {
    const double length = truncateTo2Decimals(fraction * result.gt_length_m);
    result.relative.push_back(summarize(computeRelativeErrors(
        p_est, R_est, p_gt, R_gt, matched_distances, length, result.alignment.scale)));
  }
  result.p_gt_matched = std::move(p_gt);
  return result;
}

}  // namespace walkvio::eval
