// The figure data of `walkvio bench` (figures/plot_data.json, the input of
// tools/plots/plot_bench.py) and the list of figures the script draws from it.
#include "walkvio/bench/figures.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/time.hpp"

namespace walkvio::bench {
namespace {
namespace fs = std::filesystem;

nlohmann::json xy(const std::vector<Eigen::Vector3d>& points, std::size_t max_points) {
  const std::size_t step =
      std::max<std::size_t>(1, points.size() / std::max<std::size_t>(1, max_points));
  nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
  for (std::size_t i = 0; i < points.size(); i += step) {
    x.push_back(points[i].x());
    y.push_back(points[i].y());
  }
  return {{"x", x}, {"y", y}};
}

const BenchRun* firstOkRun(const std::vector<BenchRun>& runs, const std::string& name,
                           std::uint64_t seed, const std::string& mode) {
  for (const BenchRun& r : runs) {
    if (r.ok && r.sequence.name() == name && r.sequence.seed == seed && r.mode == mode) return &r;
  }
  return nullptr;
}

nlohmann::json sequenceData(const BenchConfig& config, const std::vector<BenchRun>& runs,
                            const GroundTruthById& ground_truth, const std::string& name) {
  const std::uint64_t seed = config.seeds.front();
  std::vector<Eigen::Vector3d> gt;
  const auto it = ground_truth.find(name + "_s" + std::to_string(seed));
  if (it != ground_truth.end()) {
    for (const StampedPose& p : it->second) gt.push_back(p.T_world_body.translation());
  }
  nlohmann::json top = nlohmann::json::array();
  nlohmann::json relative = nlohmann::json::array();
  for (const std::string& mode : config.modes) {
    if (const BenchRun* r = firstOkRun(runs, name, seed, mode)) {
      nlohmann::json t = xy(r->eval.absolute.p_est_aligned, 3000);
      t["mode"] = mode;
      t["rmse_m"] = r->eval.ate_trans_m.rmse;
      top.push_back(t);
    }
    std::vector<double> distance_sum;
    std::vector<int> distance_n;
    std::vector<std::vector<double>> pooled;
    for (const BenchRun& r : runs) {
      if (!r.ok || r.mode != mode || r.sequence.name() != name) continue;
      for (std::size_t k = 0; k < r.eval.relative.size(); ++k) {
        if (pooled.size() <= k) {
          pooled.resize(k + 1);
          distance_sum.resize(k + 1, 0.0);
          distance_n.resize(k + 1, 0);
        }
        const auto& e = r.eval.relative[k].errors;
        pooled[k].insert(pooled[k].end(), e.trans_m.begin(), e.trans_m.end());
        distance_sum[k] += e.distance_m;
        ++distance_n[k];
      }
    }
    nlohmann::json distances = nlohmann::json::array();
    for (std::size_t k = 0; k < pooled.size(); ++k)
      distances.push_back(distance_sum[k] / distance_n[k]);
    relative.push_back({{"mode", mode}, {"distances_m", distances}, {"trans_m", pooled}});
  }
  return {
      {"name", name}, {"seed", seed}, {"gt", xy(gt, 3000)}, {"top", top}, {"relative", relative}};
}

/// Gamma's eigenvalues over time in each sequence's first-seed walk-vio run (tracking frames).
nlohmann::json gammaData(const BenchConfig& config, const std::vector<BenchRun>& runs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [path, motion] : config.sequences) {
    const BenchRun* r = firstOkRun(runs, path + "_" + motion, config.seeds.front(), kProposedMode);
    if (r == nullptr || r->frames.empty()) continue;
    nlohmann::json t = nlohmann::json::array(), eig = nlohmann::json::array();
    const TimeNs t0 = r->frames.front().result.t_ns;
    for (const odometry::PipelineFrame& f : r->frames) {
      if (f.result.status != estimator::EstimatorStatus::kTracking) continue;
      t.push_back(nsToSeconds(f.result.t_ns - t0));
      const Eigen::Vector3d& l = f.result.gamma_eigenvalues;
      eig.push_back({l.x(), l.y(), l.z()});
    }
    out.push_back({{"path", path},
                   {"motion", motion},
                   {"seed", r->sequence.seed},
                   {"t_s", t},
                   {"eigenvalues", eig}});
  }
  return out;
}

}  // namespace

FigureData writeFigureData(const std::string& bench_dir, const BenchConfig& config,
                           const std::vector<BenchRun>& runs, const GroundTruthById& ground_truth) {
  const fs::path dir = fs::path(bench_dir) / "figures";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir.string() + ": cannot create: " + ec.message());

  std::vector<BenchFigure> figures;
  nlohmann::json data;
  data["modes"] = config.modes;
  data["sequences"] = nlohmann::json::array();
  const std::string seed = std::to_string(config.seeds.front());
  for (const auto& [path, motion] : config.sequences) {
    const std::string name = path + "_" + motion;
    data["sequences"].push_back(sequenceData(config, runs, ground_truth, name));
    figures.push_back({"figures/top_" + name + ".png", "top view, " + name + " seed " + seed, ""});
    figures.push_back({"figures/relerr_" + name + ".png",
                       "relative translation error by distance, " + name, "all seeds pooled"});
  }
  figures.push_back({"figures/top_all.png", "top views of every sequence, seed " + seed, ""});
  data["gamma"] = gammaData(config, runs);
  if (!data["gamma"].empty()) {
    figures.push_back({"figures/gamma_eigenvalues.png",
                       "Gamma's eigenvalues over time, small vs large motion", "seed " + seed});
  } else {
    const bool listed =
        std::find(config.modes.begin(), config.modes.end(), kProposedMode) != config.modes.end();
    figures.push_back({"", "Gamma's eigenvalues over time",
                       listed ? "skipped: no successful walk-vio run"
                              : "skipped: walk-vio is not among --modes"});
  }

  const std::string data_path = (dir / "plot_data.json").string();
  {
    std::ofstream out(data_path);
    if (!out) throw Error(data_path + ": cannot write");
    out << data.dump();
  }
  return {dir.string(), data_path, figures};
}

void checkFiguresWritten(const std::string& bench_dir, const std::vector<BenchFigure>& figures) {
  for (const BenchFigure& f : figures) {
    if (!f.file.empty() && !fs::exists(fs::path(bench_dir) / f.file)) {
      throw Error(f.file + ": not written by the plotting script");
    }
  }
}

std::vector<BenchFigure> skippedFigures(const std::vector<BenchFigure>& figures,
                                        const std::string& reason) {
  std::vector<BenchFigure> skipped;
  for (const BenchFigure& f : figures) {
    if (f.file.empty()) {
      skipped.push_back(f);
    } else {
      skipped.push_back({"", f.what, "not drawn: " + reason});
    }
  }
  return skipped;
}

}  // namespace walkvio::bench
