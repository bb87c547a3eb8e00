// walkvio eval: trajectory evaluation as the rpg trajectory evaluation tool does it.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "plot_script.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/eval/report.hpp"
#include "walkvio/io/trajectory_io.hpp"

namespace walkvio::apps {

namespace {

struct EvalArgs {
  std::string gt;
  std::vector<std::string> est;
  std::vector<std::string> labels;
  std::string align = "posyaw";
  int align_frames = -1;
  double max_dt_s = 0.02;
  double offset_s = 0.0;
  std::string json;
  std::string plots;
};

/// DIR/plot_data.json, drawn by tools/plots/plot_eval.py into DIR/trajectories_top.png and
/// DIR/relative_errors.png (a warning with the command to run when the script cannot run).
void writePlots(const std::string& dir, const std::string& title,
                const std::vector<eval::LabeledResult>& results) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create plot folder: " + ec.message());
  const std::string data_path = (fs::path(dir) / "plot_data.json").string();
  {
    std::ofstream out(data_path);
    if (!out) throw Error(data_path + ": cannot write");
    out << eval::formatPlotData(title, results);
  }
  if (!runPlotScript("plot_eval.py", {data_path, dir}).empty()) return;
  for (const char* png : {"trajectories_top.png", "relative_errors.png"}) {
    log::info("wrote {}", (fs::path(dir) / png).string());
  }
}

int runEval(const EvalArgs& args) {
  const auto type = eval::parseAlignmentType(args.align);
  if (!type) throw InvalidArgument("--align: unknown alignment '" + args.align + "'");
  if (!args.labels.empty() && args.labels.size() != args.est.size()) {
    throw InvalidArgument("--label: give one label per --est (" + std::to_string(args.est.size()) +
                          " estimates, " + std::to_string(args.labels.size()) + " labels)");
  }
  eval::EvalOptions options;
  options.align = *type;
  options.align_num_frames = args.align_frames;
  options.association.max_dt_ns = secondsToNs(args.max_dt_s);
  options.association.offset_ns = secondsToNs(args.offset_s);

  const std::string gt_path = io::resolveTrajectoryPath(args.gt);
  const std::vector<StampedPose> ground_truth = io::readTrajectory(gt_path);
  std::vector<eval::LabeledResult> results;
  for (std::size_t i = 0; i < args.est.size(); ++i) {
    eval::LabeledResult r;
    r.file = args.est[i];
    r.label = args.labels.empty() ? args.est[i] : args.labels[i];
    try {
      r.result = eval::evaluate(ground_truth, io::readEstimateTrajectory(args.est[i]), options);
    } catch (const ParseError&) {
      throw;
    } catch (const Error& e) {
      throw Error(args.est[i] + ": " + e.what());
    }
    results.push_back(std::move(r));
  }

  std::cout << eval::formatTable(gt_path, options, results) << std::flush;
  if (!args.json.empty()) {
    std::ofstream out(args.json);
    if (!out) throw Error(args.json + ": cannot open for writing");
    out << eval::formatJson(gt_path, options, results);
    log::info("wrote {}", args.json);
  }
  if (!args.plots.empty()) {
    // Title: the sequence folder's name when --gt is a dataset folder, else the file's stem.
    namespace fs = std::filesystem;
    fs::path gt_arg = fs::path(args.gt).lexically_normal();
    if (!gt_arg.has_filename()) gt_arg = gt_arg.parent_path();
    const std::string title =
        fs::is_directory(gt_arg) ? gt_arg.filename().string() : gt_arg.stem().string();
    writePlots(args.plots, title, results);
  }
  return 0;
}

}  // namespace

Command addEvalCommand(CLI::App& root) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* app = root.add_subcommand(
      "eval", "Evaluate estimated trajectories against ground truth (rpg trajectory evaluation)");
  app->add_option("--gt", args->gt,
                  "Ground truth: TUM file, EuRoC ground-truth CSV, or a dataset folder")
      ->required();
  app->add_option("--est", args->est, "Estimated trajectory (TUM or EuRoC CSV); repeat for more")
      ->required();
  app->add_option("--label", args->labels, "Name of each estimate in the table (one per --est)");
  app->add_option("--align", args->align, "Alignment: posyaw, se3, sim3 or none")
      ->check(CLI::IsMember({"posyaw", "se3", "sim3", "none"}))
      ->capture_default_str();
  app->add_option("--align-frames", args->align_frames,
                  "Align on the first N matched frames (-1: all)")
      ->capture_default_str();
  app->add_option("--max-dt", args->max_dt_s, "Association bound |dt| < MAX_DT [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--offset", args->offset_s, "Time offset added to ground-truth stamps [s]")
      ->capture_default_str();
  app->add_option("--json", args->json, "Write the results as JSON to this file");
  app->add_option("--plots", args->plots,
                  "Write PNG plots (top view, relative-error boxplots) into this folder");
  return {app, [args] { return runEval(*args); }};
}

}  // namespace walkvio::apps
