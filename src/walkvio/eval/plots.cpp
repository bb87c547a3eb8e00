#include "walkvio/eval/plots.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "plot_eval_script.hpp"  // generated: kPlotEvalScript
#include "walkvio/core/errors.hpp"

namespace walkvio::eval {

namespace {

std::string pythonInterpreter() {
  if (const char* env = std::getenv("WALKVIO_PYTHON")) return env;
  if (std::filesystem::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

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

  const std::string command = shellQuote(pythonInterpreter()) + " - " + shellQuote(data_path) +
                              " " + shellQuote(dir) + " > /dev/null";
  std::FILE* pipe = popen(command.c_str(), "w");
  if (pipe == nullptr) throw Error("cannot start the plotting interpreter: " + command);
  std::fputs(kPlotEvalScript, pipe);
  const int status = pclose(pipe);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw Error("plotting failed (" + command +
                "); is python3-matplotlib installed? Run scripts/install-deps.sh");
  }
  return {(fs::path(dir) / "trajectories_top.png").string(),
          (fs::path(dir) / "relative_errors.png").string()};
}

}  // namespace walkvio::eval
