#pragma once
// PNG plots of evaluation results, drawn by matplotlib (Debian's python3-matplotlib): top view of
// the aligned trajectories against ground truth, and relative-error boxplots per sub-trajectory
// length. The plotting script is compiled into the library and run with the Python interpreter
// named by $WALKVIO_PYTHON, else /usr/bin/python3, else python3 on PATH.

#include <string>
#include <vector>

#include "walkvio/eval/report.hpp"

namespace walkvio::eval {

/// Writes <dir>/trajectories_top.png, <dir>/relative_errors.png (and the data behind them,
/// <dir>/plot_data.json); returns the PNG paths. Throws walkvio::Error if the folder cannot be
/// created or the interpreter fails (e.g. matplotlib missing: run scripts/install-deps.sh).
std::vector<std::string> writePlots(const std::string& dir, const std::string& title,
                                    const std::vector<LabeledResult>& results);

}  // namespace walkvio::eval
