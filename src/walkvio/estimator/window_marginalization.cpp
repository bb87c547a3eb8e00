// Marginalization of the oldest or second newest frame into the window prior, and the slides
// (see window_marginalization.hpp).
#include "walkvio/estimator/window_marginalization.hpp"

#include <memory>
#include <vector>

#include "walkvio/estimator/factors/imu_factor.hpp"
#include "walkvio/estimator/factors/leg_factor.hpp"
#include "walkvio/estimator/reprojection_terms.hpp"
#include "walkvio/estimator/window_problem.hpp"

namespace walkvio::estimator {

namespace {

/// A Marginalizer that knows the window's pose blocks and its constant blocks.
Marginalizer windowMarginalizer(const SlidingWindow& window, const EstimatorOptions& options) {
  Marginalizer marginalizer;
  for (const auto& pose : window.frames.pose) {
    marginalizer.setBlockKind(pose.data(), BlockKind::kPose);
  }
  for (const auto& ext : window.frames.T_body_cam) {
    marginalizer.setBlockKind(ext.data(), BlockKind::kPose);
    if (!options.estimate_extrinsics) marginalizer.setBlockConstant(ext.data());
  }
  if (!options.estimate_td) marginalizer.setBlockConstant(window.frames.td.data());
  return marginalizer;
}

/// The prior (or bias prior), IMU and leg terms on the oldest frame's pose and speed-bias.
void addOldestStateTerms(SlidingWindow& window, const MarginalizationInputs& in,
                         Marginalizer& marginalizer) {
  const EstimatorOptions& options = in.options;
  const Eigen::Vector3d g_world(0.0, 0.0, -options.gravity_m_s2);
  double* pose0 = window.pose(0);
  double* sb0 = window.speedBias(0);
  const WindowPrior& prior = window.prior;
  if (prior.prior) {
    std::vector<bool> drop;
    for (double* b : prior.blocks) drop.push_back(b == pose0 || b == sb0);
    marginalizer.addTerm(
        {std::make_shared<MarginalizationFactor>(prior.prior), nullptr, prior.blocks, drop});
  } else if (options.use_imu) {
    marginalizer.addTerm({std::shared_ptr<const ceres::CostFunction>(makeBiasPrior(prior, options)),
                          nullptr,
                          {sb0},
                          {true}});
  }
  const auto& pre1 = window.frames.preintegration[1];
  if (options.use_imu && pre1 && pre1->deltaTimeS() <= kMaxPreintegrationS) {
    marginalizer.addTerm({std::make_shared<ImuFactor>(*pre1, g_world),
                          nullptr,
                          {pose0, sb0, window.pose(1), window.speedBias(1)},
                          {true, true, false, false}});
  }
  for (const LegTerm& term : in.legs.factors(window, 1)) {
    marginalizer.addTerm(
        {std::make_shared<LegFactor>(term.pair), term.loss, {pose0, window.pose(1)}, {true, false}});
  }
}

/// The reprojection terms of the landmarks anchored at the oldest frame (dropped with it).
void addOldestReprojectionTerms(SlidingWindow& window, const FeatureManager& features,
                                const MarginalizationInputs& in, Marginalizer& marginalizer) {
  const EstimatorOptions& options = in.options;
  const Eigen::Matrix2d sqrt_info = options.focal_length_px /
                                    options.solver.reprojection_sigma_px *
                                    Eigen::Matrix2d::Identity();
  std::shared_ptr<const ceres::LossFunction> loss(in.reprojection_loss,
                                                  [](const ceres::LossFunction*) {});
  double* pose0 = window.pose(0);
  double* ext0 = window.frames.T_body_cam[0].data();
  double* ext1 = window.frames.T_body_cam[1].data();
  double* td = window.frames.td.data();
  LandmarkBlocks& landmarks = window.landmarks;
  for (std::size_t f = 0; f < landmarks.ids.size(); ++f) {
    const FeatureTrack& track = features.features().at(landmarks.ids[f]);
    if (track.anchor_frame != 0) continue;
    double* lambda = landmarks.inverse_depth[f].data();
    const FeatureFrameObservation& anchor = track.observations.front();
    for (std::size_t k = 0; k < track.observations.size(); ++k) {
      auto term = reprojectionTerm(
          anchor, track.observations[k], k == 0, sqrt_info, options.solver.reprojection_huber_px,
          {pose0, window.pose(static_cast<int>(k)), ext0, ext1, lambda, td});
      if (!term) continue;
      MarginalizationTerm m{std::move(term->cost), term->robust ? loss : nullptr, {}, {}};
      for (int b = 0; b < term->num_blocks; ++b) {
        double* block = term->blocks[static_cast<std::size_t>(b)];
        m.parameter_blocks.push_back(block);
        m.drop.push_back(block == pose0 || block == lambda);  // the oldest frame and its landmark
      }
      marginalizer.addTerm(std::move(m));
    }
  }
}

}  // namespace

void marginalizeAndSlide(bool keyframe, bool initialized, SlidingWindow& window,
                         FeatureManager& features, const MarginalizationInputs& inputs) {
  if (window.newest < inputs.options.window_size) return;
  if (keyframe) {
    if (initialized) marginalizeOldest(window, features, inputs);
    slideOldest(window, features, initialized);
  } else {
    if (initialized) marginalizeSecondNewest(window, inputs.options);
    slideSecondNewest(window, features);
  }
}

void marginalizeOldest(SlidingWindow& window, const FeatureManager& features,
                       const MarginalizationInputs& inputs) {
  Marginalizer marginalizer = windowMarginalizer(window, inputs.options);
  addOldestStateTerms(window, inputs, marginalizer);
  addOldestReprojectionTerms(window, features, inputs, marginalizer);
  auto prior = marginalizer.marginalize();
  WindowPrior& out = window.prior;
  out.blocks.clear();
  if (!prior) {
    out.prior.reset();
    return;
  }
  // After the slide, slot i's values live in slot i - 1.
  for (auto& block : prior->blocks) {
    double* address = block.address;
    for (int i = 1; i < window.frames.size(); ++i) {
      if (address == window.pose(i)) {
        address = window.pose(i - 1);
      } else if (address == window.speedBias(i)) {
        address = window.speedBias(i - 1);
      }
    }
    out.blocks.push_back(address);
  }
  out.prior = std::make_shared<const MarginalizationPrior>(std::move(*prior));
}

void marginalizeSecondNewest(SlidingWindow& window, const EstimatorOptions& options) {
  WindowPrior& state = window.prior;
  if (!state.prior) return;
  double* pose_s = window.pose(window.newest - 1);
  double* sb_s = window.speedBias(window.newest - 1);
  std::vector<bool> drop;
  bool any = false;
  for (double* b : state.blocks) {
    drop.push_back(b == pose_s || b == sb_s);
    any = any || drop.back();
  }
  if (!any) return;
  Marginalizer marginalizer = windowMarginalizer(window, options);
  marginalizer.addTerm(
      {std::make_shared<MarginalizationFactor>(state.prior), nullptr, state.blocks, drop});
  auto prior = marginalizer.marginalize();
  state.blocks.clear();
  if (!prior) {
    state.prior.reset();
    return;
  }
  double* pose_n = window.pose(window.newest);
  double* sb_n = window.speedBias(window.newest);
  for (auto& block : prior->blocks) {
    double* address = block.address;
    if (address == pose_n) address = pose_s;
    if (address == sb_n) address = sb_s;
    state.blocks.push_back(address);
  }
  state.prior = std::make_shared<const MarginalizationPrior>(std::move(*prior));
}

void slideOldest(SlidingWindow& window, FeatureManager& features, bool initialized) {
  const Se3 T_b_c0 = window.frames.T_body_cam_of(0);
  const Se3 T_w_c_old = window.frames.T_world_body(0) * T_b_c0;
  const Se3 T_w_c_new = window.frames.T_world_body(1) * T_b_c0;
  window.shiftOutOldest();
  if (initialized) {
    features.removeOldest(T_w_c_old, T_w_c_new);
  } else {
    features.removeOldestUninitialized();
  }
}

void slideSecondNewest(SlidingWindow& window, FeatureManager& features) {
  features.removeSecondNewest(window.newest - 1);
  window.mergeNewestIntoSecondNewest();
}

}  // namespace walkvio::estimator
