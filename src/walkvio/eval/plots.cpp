#include "walkvio/eval/plots.hpp"


#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "plot_eval_script.hpp"  // generated: kPlotEvalScript
#include "walkvio/core/errors.hpp"
#include "walkvio/eval/python_script.hpp"

namespace walkvio::eval {


std::vector<std::string> writePlots(const std::string& dir, const std::string& title,
                                    const std::vector<LabeledResult>& results) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create plot folder: " + ec.message());
  if (results.empty()) throw Error("writePlots: no results to plot");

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
  const std::string data_path = (fs::path(dir) / "plot_data.json").string();
  {
    std::ofstream out(data_path);
    if (!out) throw Error(data_path + ": cannot write");
    out << data.dump();
  }

  runPythonScript(kPlotEvalScript, {data_path, dir});
  return {(fs::path(dir) / "trajectories_top.png").string(),
          (fs::path(dir) / "relative_errors.png").string()};
}

}  // namespace walkvio::eval
