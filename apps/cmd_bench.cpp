// walkvio bench: the paper's Table I and more (issue 8, design section 9). Generates the suite's
// sequences with fixed seeds, runs each mode on each, evaluates, and writes table.md,
// results.json, timing.md and figures/ into --out. The work is bench_runner, the files
// bench_report.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "bench_report.hpp"
#include "bench_runner.hpp"
#include "command.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/core/stopwatch.hpp"
#include "walkvio/odometry/run_dataset.hpp"

namespace walkvio::apps {
namespace {
namespace fs = std::filesystem;

struct BenchArgs {
  std::string out;
  std::string suite = "paper";
  double seconds = 0.0;  // 0: the suite's default
  double speed = 0.4;
  int seeds = 5;
  std::vector<std::uint64_t> seed_list;
  std::string modes = "vio,vio-leg,walk-vio";
  std::string config;
  int jobs = 2;
  bool force = false;
};

std::vector<std::string> parseModes(const std::string& text) {
  std::vector<std::string> modes;
  std::stringstream ss(text);
  for (std::string m; std::getline(ss, m, ',');) {
    if (m.empty()) continue;
    odometry::runModeFromString(m);  // throws InvalidArgument naming the valid modes
    if (std::find(modes.begin(), modes.end(), m) != modes.end()) {
      throw InvalidArgument("--modes: '" + m + "' given twice");
    }
    modes.push_back(m);
  }
  if (modes.empty()) throw InvalidArgument("--modes: no mode given");
  return modes;
}

BenchConfig makeConfig(const BenchArgs& a) {
  BenchConfig c;
  c.suite = a.suite;
  if (a.suite == "paper") {
    for (const char* path : {"square", "circle", "figure8"}) {
      for (const char* motion : {"small", "large"}) c.sequences.emplace_back(path, motion);
    }
  } else {
    c.sequences = {{"circle", "small"}, {"circle", "large"}};
  }
  c.seconds = a.seconds > 0.0 ? a.seconds : (a.suite == "paper" ? 30.0 : 20.0);
  c.speed_m_s = a.speed;
  if (!a.seed_list.empty()) {
    c.seeds = a.seed_list;
  } else {
    for (int s = 1; s <= a.seeds; ++s) c.seeds.push_back(static_cast<std::uint64_t>(s));
  }
  for (std::size_t i = 0; i < c.seeds.size(); ++i) {
    if (std::find(c.seeds.begin(), c.seeds.begin() + static_cast<std::ptrdiff_t>(i), c.seeds[i]) !=
        c.seeds.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw InvalidArgument("--seed-list: seed " + std::to_string(c.seeds[i]) + " given twice");
    }
  }
  c.modes = parseModes(a.modes);
  c.jobs = a.jobs;
  c.estimator_config = a.config;
  return c;
}

void writeFile(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  if (!out) throw Error(file.string() + ": cannot open for writing");
  out << text;
  log::info("wrote {}", file.string());
}

int runBenchCommand(const BenchArgs& args) {
  const Stopwatch stopwatch;
  const BenchConfig config = makeConfig(args);
  const fs::path out(args.out);
  fs::create_directories(out);
  log::info("bench: suite {} ({} sequences x {} seeds, {} s each), modes {}, {} job(s) -> {}",
            config.suite, config.sequences.size(), config.seeds.size(), config.seconds, args.modes,
            config.jobs, out.string());

  const BenchOutcome outcome = runBench(config, out.string(), args.force);
  bool plots_ok = true;
  std::vector<BenchFigure> figures;
  try {
    figures = writeBenchPlots(out.string(), config, outcome.runs, outcome.ground_truth);
  } catch (const Error& e) {
    log::error("bench: figures: {}", e.what());
    figures.push_back({"", "figures", std::string("failed: ") + e.what()});
    plots_ok = false;
  }
  const std::vector<BenchRow> rows = aggregateRows(config, outcome.runs);
  const std::vector<ModeTiming> timing = computeTiming(config, outcome.runs);
  const double total_s = stopwatch.elapsedS();

  const std::string table = formatBenchTable(config, rows, outcome.runs, figures);
  writeFile(out / "table.md", table);
  writeFile(out / "timing.md", formatTimingTable(config, timing, total_s, outcome.generation_s));
  nlohmann::json results = benchResultsJson(config, outcome.runs, rows, timing, figures);
  results["wall_time_s"] = total_s;
  results["generation"] = {{"generated", outcome.generated},
                           {"reused", outcome.reused},
                           {"wall_time_s", outcome.generation_s}};
  writeFile(out / "results.json", results.dump(1) + "\n");
  std::cout << table << std::flush;

  const auto failed = std::count_if(outcome.runs.begin(), outcome.runs.end(),
                                    [](const BenchRun& r) { return !r.ok; });
  log::info("bench: {} of {} runs succeeded in {:.0f} s", outcome.runs.size() - failed,
            outcome.runs.size(), total_s);
  if (failed > 0) log::error("bench: {} run(s) failed (see table.md, 'Failed runs')", failed);
  return failed == 0 && plots_ok ? 0 : 1;
}

}  // namespace

Command addBenchCommand(CLI::App& root) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* app = root.add_subcommand(
      "bench", "Benchmark: generate the suite, run every mode, write the paper's Table I and more");
  app->add_option("--out", a->out, "output folder (data/, runs/, figures/, table.md, ...)")
      ->required();
  app->add_option("--suite", a->suite,
                  "paper: {square, circle, figure8} x {small, large}; quick: circle x {small, "
                  "large}, 20 s")
      ->check(CLI::IsMember({"paper", "quick"}))
      ->capture_default_str();
  app->add_option("--seconds", a->seconds,
                  "duration of each sequence [s] (default: 30 for paper, 20 for quick)")
      ->check(CLI::PositiveNumber);
  app->add_option("--speed", a->speed, "commanded walking speed [m/s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app->add_option("--seeds", a->seeds, "number of seeds per sequence: seeds 1..K")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app->add_option("--seed-list", a->seed_list,
                  "explicit seeds (comma separated), instead of --seeds")
      ->delimiter(',');
  app->add_option("--modes", a->modes,
                  "comma-separated modes: vio, vio-leg, walk-vio, leg-inertial")
      ->capture_default_str();
  app->add_option("--config", a->config,
                  "estimator configuration for every run (walkvio run --config)")
      ->check(CLI::ExistingFile);
  app->add_option("--jobs", a->jobs, "sequences processed in parallel (threads; 2 for this project's 2-core target machine)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app->add_flag("--force", a->force, "regenerate the sequences even when complete ones exist");
  return {app, [a] { return runBenchCommand(*a); }};
}

}  // namespace walkvio::apps
