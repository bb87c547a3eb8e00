#include "walkvio/eval/report.hpp"

#include <iomanip>
#include <locale>
#include <nlohmann/json.hpp>
#include <sstream>

#include "walkvio/core/errors.hpp"

namespace walkvio::eval {

namespace {

/// value with `decimals` fixed decimals, independent of the global locale.
std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

nlohmann::json toJson(const Statistics& s) {
  return {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median},          {"std", s.std},
          {"min", s.min},   {"max", s.max},   {"num_samples", s.num_samples}};
}

std::string alignDescription(const EvalOptions& options) {
  return toString(options.align) +
         (options.align_num_frames < 0
              ? std::string(" (all frames)")
              : " (first " + std::to_string(options.align_num_frames) + " frames)");
}

}  // namespace

std::string formatTable(const std::string& gt_file, const EvalOptions& options,
                        const std::vector<LabeledResult>& results) {
  std::ostringstream out;
  const double gt_length = results.empty() ? 0.0 : results.front().result.gt_length_m;
  out << "ground truth: " << gt_file << "  (length " << fixed(gt_length, 3) << " m), alignment "
      << alignDescription(options) << "\n";
  std::size_t label_width = 8;
  for (const auto& r : results) label_width = std::max(label_width, r.label.size() + 2);
  out << pad("estimate", label_width) << pad("matched", 9) << pad("rmse[m]", 10) << pad("mean", 10)
      << pad("median", 10) << pad("std", 10) << pad("min", 10) << pad("max", 10)
      << pad("rot[deg]", 10);
  if (!results.empty()) {
    for (const auto& rel : results.front().result.relative) {
      out << pad("RE@" + fixed(rel.errors.distance_m, 2) + "m[%]", 15);
    }
  }
  out << "\n";
  for (const auto& r : results) {
    const EvalResult& e = r.result;
    out << pad(r.label, label_width) << pad(std::to_string(e.n_matched), 9)
        << pad(fixed(e.ate_trans_m.rmse, 4), 10) << pad(fixed(e.ate_trans_m.mean, 4), 10)
        << pad(fixed(e.ate_trans_m.median, 4), 10) << pad(fixed(e.ate_trans_m.std, 4), 10)
        << pad(fixed(e.ate_trans_m.min, 4), 10) << pad(fixed(e.ate_trans_m.max, 4), 10)
        << pad(fixed(e.ate_rot_deg.rmse, 3), 10);
    for (const auto& rel : e.relative) {
      out << pad(rel.trans_perc.num_samples == 0 ? std::string("-") : fixed(rel.trans_perc.mean, 3),
                 15);
    }
    out << "\n";
  }
  return out.str();
}

std::string formatJson(const std::string& gt_file, const EvalOptions& options,
                       const std::vector<LabeledResult>& results) {
  nlohmann::json doc;
  doc["ground_truth"] = gt_file;
  doc["align"] = toString(options.align);
  doc["align_num_frames"] = options.align_num_frames;
  doc["max_dt_s"] = nsToSeconds(options.association.max_dt_ns);
  doc["offset_s"] = nsToSeconds(options.association.offset_ns);
  nlohmann::json estimates = nlohmann::json::array();
  for (const auto& r : results) {
    const EvalResult& e = r.result;
    nlohmann::json j;
    j["label"] = r.label;
    j["file"] = r.file;
    j["n_est"] = e.n_est;
    j["n_matched"] = e.n_matched;
    j["gt_length_m"] = e.gt_length_m;
    j["ate_rmse_m"] = e.ate_trans_m.rmse;
    j["ate_max_m"] = e.ate_trans_m.max;
    j["ate_trans_m"] = toJson(e.ate_trans_m);
    j["ate_rot_deg"] = toJson(e.ate_rot_deg);
    const Eigen::Matrix3d& R = e.alignment.R_gt_est;
    j["alignment"] = {
        {"scale", e.alignment.scale},
        {"R_gt_est",
         {{R(0, 0), R(0, 1), R(0, 2)}, {R(1, 0), R(1, 1), R(1, 2)}, {R(2, 0), R(2, 1), R(2, 2)}}},
        {"t_gt_est",
         {e.alignment.t_gt_est.x(), e.alignment.t_gt_est.y(), e.alignment.t_gt_est.z()}}};
    nlohmann::json rel = nlohmann::json::array();
    for (const auto& s : e.relative) {
      rel.push_back({{"distance_m", s.errors.distance_m},
                     {"n", s.trans_m.num_samples},
                     {"trans_m", toJson(s.trans_m)},
                     {"trans_perc", toJson(s.trans_perc)},
                     {"yaw_deg", toJson(s.yaw_deg)},
                     {"gravity_deg", toJson(s.gravity_deg)},
                     {"rot_deg", toJson(s.rot_deg)},
                     {"rot_deg_per_m", toJson(s.rot_deg_per_m)}});
    }
    j["relative_errors"] = rel;
    estimates.push_back(j);
  }
  if (!results.empty()) {
    doc["ate_rmse_m"] = estimates[0]["ate_rmse_m"];
    doc["ate_max_m"] = estimates[0]["ate_max_m"];
    doc["n_matched"] = estimates[0]["n_matched"];
  }
  doc["estimates"] = estimates;
  return doc.dump(2) + "\n";
}

std::string formatPlotData(const std::string& title, const std::vector<LabeledResult>& results) {
  if (results.empty()) throw Error("formatPlotData: no results to plot");
  nlohmann::json data;
  data["title"] = title;
  nlohmann::json gt_x = nlohmann::json::array(), gt_y = nlohmann::json::array();
  for (const auto& p : results.front().result.p_gt_matched) {
    gt_x.push_back(p.x());
    gt_y.push_back(p.y());
  }
  data["ground_truth"] = {{"x", gt_x}, {"y", gt_y}};
  nlohmann::json estimates = nlohmann::json::array();
  for (const auto& r : results) {
    nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
    for (const auto& p : r.result.absolute.p_est_aligned) {
      x.push_back(p.x());
      y.push_back(p.y());
    }
    nlohmann::json rel = nlohmann::json::array();
    for (const auto& s : r.result.relative) {
      rel.push_back({{"distance_m", s.errors.distance_m}, {"trans_m", s.errors.trans_m}});
    }
    estimates.push_back({{"label", r.label}, {"x", x}, {"y", y}, {"relative", rel}});
  }
  data["estimates"] = estimates;
  return data.dump();
}

}  // namespace walkvio::eval
