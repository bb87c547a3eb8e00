#pragma once
// The `--stats` JSON of one run: per-frame timings, feature counts, keyframe flag, leg-factor and
// Gamma diagnostics (design section 6). Shared by `walkvio run` and `walkvio bench`.

#include <nlohmann/json.hpp>

#include "walkvio/io/run_dataset.hpp"

namespace walkvio::apps {

nlohmann::json frameStatsJson(const estimator::PipelineFrame& frame);
nlohmann::json runStatsJson(const io::RunRequest& request, const io::RunOutput& output);

}  // namespace walkvio::apps
