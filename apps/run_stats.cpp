#include "run_stats.hpp"

namespace walkvio::apps {

nlohmann::json frameStatsJson(const estimator::PipelineFrame& f) {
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
          {"total_ms", f.total_ms},
          {"solver_iterations", r.solver_iterations},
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

nlohmann::json runStatsJson(const io::RunRequest& request, const io::RunOutput& output) {
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& f : output.frames) frames.push_back(frameStatsJson(f));
  return {{"dataset", request.dataset},
          {"mode", io::toString(request.mode)},
          {"wall_time_s", output.wall_s},
          {"data_time_s", output.data_s},
          {"real_time_factor", output.wall_s > 0.0 ? output.data_s / output.wall_s : 0.0},
          {"resets", output.resets},
          {"frames", frames}};
}

}  // namespace walkvio::apps
