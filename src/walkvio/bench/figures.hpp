#pragma once
// The data behind the figures of `walkvio bench`: DIR/figures/plot_data.json, drawn by
// tools/plots/plot_bench.py (matplotlib) into DIR/figures/*.png. This module writes the data and
// lists the figures the script draws from it; it starts no process.

#include <string>
#include <vector>

#include "walkvio/bench/config.hpp"
#include "walkvio/bench/report.hpp"

namespace walkvio::bench {

struct FigureData {
  std::string dir;        ///< <bench>/figures
  std::string data_json;  ///< <bench>/figures/plot_data.json
  std::vector<BenchFigure> figures;  ///< what the script draws from it, and what is skipped
};

/// Creates DIR/figures and writes plot_data.json. Throws walkvio::Error if it cannot.
FigureData writeFigureData(const std::string& bench_dir, const BenchConfig& config,
                           const std::vector<BenchRun>& runs, const GroundTruthById& ground_truth);

/// Throws walkvio::Error naming the first listed figure the script did not write.
void checkFiguresWritten(const std::string& bench_dir, const std::vector<BenchFigure>& figures);

/// The figures as skipped (file emptied) with the reason, for when the script was not run.
std::vector<BenchFigure> skippedFigures(const std::vector<BenchFigure>& figures,
                                        const std::string& reason);

}  // namespace walkvio::bench
