#pragma once
// results.json of `walkvio bench`: every run (with its evaluation in `walkvio eval --json`'s
// format), the aggregates of table.md, the timings of timing.md and the figures.

#include <nlohmann/json.hpp>
#include <vector>

#include "walkvio/bench/aggregate.hpp"
#include "walkvio/bench/config.hpp"
#include "walkvio/bench/report.hpp"

namespace walkvio::bench {

nlohmann::json benchResultsJson(const BenchConfig& config, const std::vector<BenchRun>& runs,
                                const std::vector<BenchRow>& rows,
                                const std::vector<ModeTiming>& timing,
                                const std::vector<BenchFigure>& figures);

}  // namespace walkvio::bench
