#include "walkvio/odometry/run_stats.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>

namespace walkvio::odometry {

std::optional<double> residentSetSizeMb() {
  // statm: size resident shared text lib data dt, in pages.
  std::ifstream statm("/proc/self/statm");
  long size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages)) return std::nullopt;
  const long page_bytes = sysconf(_SC_PAGESIZE);
  if (page_bytes <= 0) return std::nullopt;
  return static_cast<double>(resident_pages) * static_cast<double>(page_bytes) / (1024.0 * 1024.0);
}

nlohmann::json frameStatsJson(const odometry::PipelineFrame& f) {
  const estimator::FrameResult& r = f.result;
  nlohmann::json gamma = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) gamma.push_back({r.gamma(i, 0), r.gamma(i, 1), r.gamma(i, 2)});
  return {{"t_ns", r.t_ns},
          {"status", estimator::toString(r.status)},
          {"keyframe", r.keyframe},
          {"frontend_ms", f.frontend_ms},
          {"build_ms", r.build_ms},
          {"solver_ms", r.solver_ms},
          {"marginalization_ms", r.marginalization_ms},
          {"estimator_ms", r.estimator_ms},
          {"total_ms", f.total_ms},
          {"solver_iterations", r.solver_iterations},
          {"solver_tried_steps", r.solver_tried_steps},
          {"solver_accepted_steps", r.solver_accepted_steps},
          {"features", r.num_features},
          {"tracked", f.num_tracked},
          {"stereo", f.num_stereo},
          {"window_features", r.num_window_features},
          {"mean_pixel_motion", {f.mean_pixel_motion.x(), f.mean_pixel_motion.y()}},
          {"leg_factors", r.leg_factors},
          {"leg_factors_gated", r.leg_factors_gated},
          {"leg_cost", r.leg_cost},
          {"gamma", gamma},
          {"gamma_eigenvalues",
           {r.gamma_eigenvalues.x(), r.gamma_eigenvalues.y(), r.gamma_eigenvalues.z()}},
          {"message", r.message}};
}

nlohmann::json runStatsJson(const odometry::RunRequest& request, const odometry::RunOutput& output,
                            const MemoryTrace* memory) {
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& f : output.frames) frames.push_back(frameStatsJson(f));
  nlohmann::json stats = {
      {"dataset", request.dataset},
      {"mode", toString(request.mode)},
      {"wall_time_s", output.wall_s},
      {"data_time_s", output.data_s},
      {"real_time_factor", output.wall_s > 0.0 ? output.data_s / output.wall_s : 0.0},
      {"resets", output.resets}};
  if (memory != nullptr) {
    const std::vector<double>& rss = memory->rss_mb_per_frame;
    nlohmann::json after_60s = nullptr;
    const std::size_t n = std::min(rss.size(), frames.size());
    for (std::size_t k = 0; k < n; ++k) {
      frames[k]["rss_mb"] = rss[k];
      constexpr TimeNs kMinute = 60'000'000'000;
      const TimeNs since_start = output.frames[k].result.t_ns - output.frames[0].result.t_ns;
      if (after_60s.is_null() && since_start >= kMinute) after_60s = rss[k];
    }
    stats["rss_mb_after_60s"] = after_60s;
    double peak = memory->rss_mb_final.value_or(0.0);
    for (const double r : rss) peak = std::max(peak, r);
    stats["rss_mb_peak"] = peak;
    stats["rss_mb_final"] = memory->rss_mb_final ? nlohmann::json(*memory->rss_mb_final) : nullptr;
  }
  stats["frames"] = frames;
  return stats;
}

}  // namespace walkvio::odometry
