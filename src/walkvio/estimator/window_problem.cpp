// One solve of the sliding window: block registration, the prior / IMU / reprojection / leg
// terms, the solve with the slip gate and the write-back (see window_problem.hpp).
#include "walkvio/estimator/window_problem.hpp"

#include <cmath>

#include "walkvio/core/log.hpp"
#include "walkvio/estimator/factors/bias_prior_factor.hpp"
#include "walkvio/estimator/factors/imu_factor.hpp"
#include "walkvio/estimator/factors/leg_factor.hpp"
#include "walkvio/estimator/reprojection_terms.hpp"

namespace walkvio::estimator {

namespace {

/// Adds the summary's tried and accepted steps (iteration 0 is the starting point).
void countSteps(const WindowSolverSummary& summary, SolveCounts& counts) {
  counts.iterations += 1 + summary.tried_steps;
  counts.tried_steps += summary.tried_steps;
  counts.accepted_steps += summary.accepted_steps;
}

WindowSolverOptions solverOptions(const SolverOptions& o) {
  WindowSolverOptions solver_options;
  solver_options.backend = o.backend;
  solver_options.max_num_iterations = o.max_num_iterations;
  solver_options.max_solver_time_s = o.max_solver_time_s;
  solver_options.function_tolerance = o.function_tolerance;
  return solver_options;
}

}  // namespace

std::unique_ptr<ceres::CostFunction> makeBiasPrior(const WindowPrior& prior,
                                                   const EstimatorOptions& options) {
  return std::make_unique<BiasPriorFactor>(prior.bias_accel, prior.bias_gyro,
                                           options.initial_accel_bias_sigma,
                                           options.initial_gyro_bias_sigma);
}

void repropagateWindow(SlidingWindow& window, const EstimatorOptions& options) {
  for (int i = 1; i <= window.newest; ++i) {
    const NavState prev = window.frames.nav(i - 1);
    auto& pre = *window.frames.preintegration[static_cast<std::size_t>(i)];
    if (pre.needsRepropagation(prev.accel_bias, prev.gyro_bias, options.repropagate_accel_bias,
                               options.repropagate_gyro_bias)) {
      pre.repropagate(prev.accel_bias, prev.gyro_bias);
    }
  }
}

WindowProblem::WindowProblem(SlidingWindow& window, const EstimatorOptions& options,
                             const ceres::Manifold* pose_manifold)
    : window_(window), options_(options), pose_manifold_(pose_manifold) {}

void WindowProblem::registerBlocks() {
  for (int i = 0; i <= window_.newest; ++i) {
    solver_.addStateBlock(window_.pose(i), 7, pose_manifold_);
    solver_.addStateBlock(window_.speedBias(i), 9);
    if (!options_.use_imu) solver_.setBlockConstant(window_.speedBias(i));
  }
  for (auto& ext : window_.frames.T_body_cam) {
    solver_.addStateBlock(ext.data(), 7, pose_manifold_);
    if (!options_.estimate_extrinsics) solver_.setBlockConstant(ext.data());
  }
  double* td = window_.frames.td.data();
  solver_.addStateBlock(td, 1);
  if (!options_.estimate_td) {
    solver_.setBlockConstant(td);
  } else {
    // Far from the truth td has spurious minima (feature velocity x td absorbs the motion).
    solver_.setBounds(td, 0, options_.td_s - options_.max_td_change_s,
                      options_.td_s + options_.max_td_change_s);
  }
}

void WindowProblem::addPrior() {
  const WindowPrior& prior = window_.prior;
  if (prior.prior) {
    solver_.addResidual(std::make_unique<MarginalizationFactor>(prior.prior), nullptr,
                        prior.blocks);
  } else if (options_.use_imu) {
    // First window: anchor the biases of its oldest frame (marginalized into the prior later).
    solver_.addResidual(makeBiasPrior(prior, options_), nullptr, {window_.speedBias(0)});
  }
}

void WindowProblem::addImuTerms() {
  const Eigen::Vector3d g_world(0.0, 0.0, -options_.gravity_m_s2);
  for (int i = 1; i <= window_.newest && options_.use_imu; ++i) {
    const auto& pre = *window_.frames.preintegration[static_cast<std::size_t>(i)];
    if (pre.deltaTimeS() > kMaxPreintegrationS) continue;
    solver_.addResidual(
        std::make_unique<ImuFactor>(pre, g_world), nullptr,
        {window_.pose(i - 1), window_.speedBias(i - 1), window_.pose(i), window_.speedBias(i)});
  }
}

int WindowProblem::addReprojectionTerms(FeatureManager& features,
                                        const ceres::LossFunction* loss) {
  const Eigen::Matrix2d sqrt_info = options_.focal_length_px /
                                    options_.solver.reprojection_sigma_px *
                                    Eigen::Matrix2d::Identity();
  LandmarkBlocks& landmarks = window_.landmarks;
  landmarks.inverse_depth.clear();
  landmarks.ids.clear();
  landmarks.inverse_depth.reserve(features.features().size());  // addresses must stay put
  double* ext0 = window_.frames.T_body_cam[0].data();
  double* ext1 = window_.frames.T_body_cam[1].data();
  double* td = window_.frames.td.data();
  std::vector<std::uint64_t> behind_camera;
  for (const auto& [id, track] : features.features()) {
    if (static_cast<int>(track.observations.size()) < options_.min_observations ||
        track.depth_m <= 0.0) {
      continue;
    }
    // One factor that cannot be evaluated at the start would abort the whole solve.
    if (!projectsInAllViews(track, window_, options_.focal_length_px)) {
      behind_camera.push_back(id);
      continue;
    }
    landmarks.inverse_depth.push_back({{1.0 / track.depth_m}});
    landmarks.ids.push_back(id);
    double* lambda = landmarks.inverse_depth.back().data();
    solver_.addLandmarkBlock(lambda);
    const FeatureFrameObservation& anchor = track.observations.front();
    for (std::size_t k = 0; k < track.observations.size(); ++k) {
      const int j = track.anchor_frame + static_cast<int>(k);
      auto term = reprojectionTerm(
          anchor, track.observations[k], k == 0, sqrt_info, options_.solver.reprojection_huber_px,
          {window_.pose(track.anchor_frame), window_.pose(j), ext0, ext1, lambda, td});
      if (!term) continue;
      solver_.addResidual(std::move(term->cost), term->robust ? loss : nullptr,
                          {term->blocks.begin(), term->blocks.begin() + term->num_blocks});
    }
  }
  for (const std::uint64_t id : behind_camera) features.features().at(id).failed = true;
  return static_cast<int>(landmarks.inverse_depth.size());
}

void WindowProblem::addLegTerms(const LegTerms& legs) {
  for (int j = 1; j <= window_.newest; ++j) {
    for (LegTerm& term : legs.factors(window_, j)) {
      leg_ids_.emplace_back(solver_.addResidual(std::make_unique<LegFactor>(term.pair),
                                                term.loss.get(),
                                                {window_.pose(j - 1), window_.pose(j)}));
      leg_terms_.push_back(std::move(term));
    }
  }
}

bool WindowProblem::solve(const LegTerms& legs, SolveCounts& counts) {
  const WindowSolverOptions solver_options = solverOptions(options_.solver);
  WindowSolverSummary summary = solver_.solve(solver_options);
  countSteps(summary, counts);
  log::debug(
      "solve at {} ns: {} residual blocks, {} steps ({} accepted), cost {:.6g} -> {:.6g}, "
      "last step -{:.2e} of the cost; ms: evaluation {:.2f}, linear solver {:.2f}, total {:.2f}",
      window_.t(window_.newest), summary.num_residual_blocks, summary.tried_steps,
      summary.accepted_steps, summary.initial_cost, summary.final_cost,
      summary.last_relative_cost_change, summary.evaluation_ms, summary.linear_solver_ms,
      summary.total_ms);
  if (gateSlips(legs, counts)) {
    summary = solver_.solve(solver_options);
    countSteps(summary, counts);
  }
  return summary.usable;
}

bool WindowProblem::gateSlips(const LegTerms& legs, SolveCounts& counts) {
  // Slip gate: a foot whose residual is implausible at the solution did not stay put; its
  // interval is marked as not in contact (for good) and the window is solved again without it.
  bool gated = false;
  for (std::size_t t = 0; t < leg_terms_.size() && options_.legs.gate; ++t) {
    if (legs.chi2(window_, leg_terms_[t]) <= options_.legs.gate_chi2) continue;
    solver_.removeResidual(*leg_ids_[t]);
    leg_ids_[t].reset();
    window_.feet(leg_terms_[t].slot_j)
        .contact_since_previous[static_cast<std::size_t>(leg_terms_[t].leg)] = false;
    ++counts.leg_factors_gated;
    gated = true;
  }
  return gated;
}

void WindowProblem::countLegTerms(SolveCounts& counts) const {
  for (const auto& id : leg_ids_) {
    if (!id) continue;
    ++counts.leg_factors;
    double cost = 0.0;
    if (solver_.residualCost(*id, &cost)) counts.leg_cost += cost;
  }
}

void WindowProblem::writeBackLandmarks(FeatureManager& features) const {
  const LandmarkBlocks& landmarks = window_.landmarks;
  auto& tracks = features.features();
  for (std::size_t f = 0; f < landmarks.inverse_depth.size(); ++f) {
    FeatureTrack& track = tracks.at(landmarks.ids[f]);
    const double lambda = landmarks.inverse_depth[f][0];
    if (std::isfinite(lambda) && lambda > 1.0 / options_.max_depth_m) {
      track.depth_m = 1.0 / lambda;
    } else {
      track.failed = true;
    }
  }
}

}  // namespace walkvio::estimator
