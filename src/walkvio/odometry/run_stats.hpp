#pragma once
// The `--stats` JSON of one run: per-frame timings, feature counts, keyframe flag, leg-factor and
// Gamma diagnostics, and the process memory over the run when it was sampled.
// Shared by `walkvio run` and `walkvio bench`.

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "walkvio/odometry/run_dataset.hpp"

namespace walkvio::odometry {

/// Resident set size of this process [MB = 2^20 bytes] from /proc/self/statm; nullopt where
/// that file does not exist or cannot be parsed (not Linux).
std::optional<double> residentSetSizeMb();

/// RSS samples of a run: one per frame fed (in feeding order, so entry k belongs to frame k of
/// RunOutput::frames), and one after the run.
struct MemoryTrace {
  std::vector<double> rss_mb_per_frame;
  std::optional<double> rss_mb_final;
};

nlohmann::json frameStatsJson(const odometry::PipelineFrame& frame);
/// With `memory`: each frame gets `rss_mb`, the top `rss_mb_after_60s` (at the first frame 60 s
/// of data after the first one; null for shorter runs), `rss_mb_peak` and `rss_mb_final`.
nlohmann::json runStatsJson(const odometry::RunRequest& request, const odometry::RunOutput& output,
                            const MemoryTrace* memory = nullptr);

}  // namespace walkvio::odometry
