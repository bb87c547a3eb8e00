#pragma once
// One nonlinear least-squares solve of the sliding window (the paper's window cost, VINS-Fusion's
// form plus the leg term):
//   min  |r_prior|^2 + sum_i |r_IMU(i-1, i)|^2 + sum_(feature, obs) rho(|r_C|^2)
//        + sum_(j, leg) rho_L(|L Gamma r_L(j-1, j)|^2)
// r_prior is the marginalization prior, or the bias prior on the oldest frame before any;
// r_IMU the preintegration factor (factors/imu_factor.hpp, g_world = (0, 0, -g)); r_C the
// reprojection factors (reprojection_terms.hpp, inverse depth in the anchor's left camera); r_L
// the leg factors (leg_terms.hpp). The blocks are registered and the terms added in a fixed
// order (the solver's parameter order is part of the result): poses and speed-biases slot by
// slot, the two extrinsics, td, then prior, IMU, reprojection and leg terms. After the solve,
// leg terms whose chi^2 exceeds the slip gate are dropped and the window is solved again; the
// inverse depths are then written back to the feature tracks.

#include <ceres/cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>

#include <memory>
#include <optional>
#include <vector>

#include "walkvio/estimator/estimator_options.hpp"
#include "walkvio/estimator/feature_manager.hpp"
#include "walkvio/estimator/leg_terms.hpp"
#include "walkvio/estimator/sliding_window.hpp"
#include "walkvio/estimator/window_solver.hpp"

namespace walkvio::estimator {

/// What one solve did, for the frame's result.
struct SolveCounts {
  int iterations = 0;  ///< as Ceres counts them: the start point and every step tried
  int tried_steps = 0;
  int accepted_steps = 0;
  int leg_factors = 0;         ///< leg terms left after the slip gate
  int leg_factors_gated = 0;   ///< leg terms dropped by the slip gate
  double leg_cost = 0.0;       ///< the remaining leg terms' final cost (after the robust loss)
};

/// The bias prior on the oldest frame's speed-bias block (first window, before any
/// marginalization prior): the biases held to window.prior's with initial_*_bias_sigma.
std::unique_ptr<ceres::CostFunction> makeBiasPrior(const WindowPrior& prior,
                                                   const EstimatorOptions& options);

/// Re-integrates every preintegration whose start biases moved beyond repropagate_*_bias.
void repropagateWindow(SlidingWindow& window, const EstimatorOptions& options);

class WindowProblem {
 public:
  WindowProblem(SlidingWindow& window, const EstimatorOptions& options,
                const ceres::Manifold* pose_manifold);

  /// Poses and speed-biases of slots 0 .. newest, the extrinsics, td (bounded when estimated).
  void registerBlocks();
  /// The marginalization prior, or (with the IMU) the bias prior of the first window.
  void addPrior();
  /// The IMU factors between consecutive slots (intervals up to kMaxPreintegrationS).
  void addImuTerms();
  /// Inverse-depth blocks and reprojection terms of the tracks with min_observations and a
  /// depth; tracks behind a camera at the start are marked failed. Returns the tracks used.
  int addReprojectionTerms(FeatureManager& features, const ceres::LossFunction* loss);
  /// The leg terms between consecutive slots (legs' weight must be up to date).
  void addLegTerms(const LegTerms& legs);
  /// Solves, applies the slip gate and re-solves without the gated terms; true when the start
  /// point could be evaluated.
  bool solve(const LegTerms& legs, SolveCounts& counts);
  /// Count and final cost of the leg terms left after the gate.
  void countLegTerms(SolveCounts& counts) const;
  /// depth = 1 / lambda of the solved tracks; a track whose lambda is not finite or beyond
  /// max_depth_m is marked failed.
  void writeBackLandmarks(FeatureManager& features) const;

 private:
  /// Drops the leg terms over the gate and opens their contact intervals; true if any.
  bool gateSlips(const LegTerms& legs, SolveCounts& counts);

  SlidingWindow& window_;
  const EstimatorOptions& options_;
  const ceres::Manifold* pose_manifold_;
  WindowSolver solver_;
  std::vector<LegTerm> leg_terms_;
  std::vector<std::optional<WindowSolver::ResidualId>> leg_ids_;
};

}  // namespace walkvio::estimator
