#pragma once
// Human- and machine-readable reports of evaluation results: a fixed-width table for the terminal
// and a JSON document (`walkvio eval --json`).

#include <string>
#include <vector>

#include "walkvio/eval/evaluate.hpp"

namespace walkvio::eval {

/// One evaluated estimate with the names it is reported under.
struct LabeledResult {
  std::string label;
  std::string file;
  EvalResult result;
};

/// Header line (ground truth, length, alignment) and one row per estimate: matched poses, ATE
/// translation statistics [m], ATE rotation rmse [deg], mean relative translation error [%] per
/// sub-trajectory length.
std::string formatTable(const std::string& gt_file, const EvalOptions& options,
                        const std::vector<LabeledResult>& results);

/// JSON with, per estimate: label, file, n_est, n_matched, ate_rmse_m, ate_max_m, ate_trans_m and
/// ate_rot_deg statistics, alignment (scale, R, t), relative_errors [{distance_m, n, trans_m,
/// trans_perc, yaw_deg, gravity_deg, rot_deg, rot_deg_per_m (statistics)}]. The first estimate's
/// ate_rmse_m, ate_max_m and n_matched are repeated at the top level for scripts.
std::string formatJson(const std::string& gt_file, const EvalOptions& options,
                       const std::vector<LabeledResult>& results);

/// The data behind the figures of `walkvio eval --plots` (plot_data.json, the input of
/// tools/plots/plot_eval.py): the title, the matched ground-truth positions of the first result
/// and, per result, its aligned positions (x, y) and its relative errors per sub-trajectory length.
/// Throws walkvio::Error when results is empty.
std::string formatPlotData(const std::string& title, const std::vector<LabeledResult>& results);

}  // namespace walkvio::eval
