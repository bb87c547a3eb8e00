#pragma once
// Marginalization and sliding of the full window (VINS-Fusion's two-way marginalization, Schur
// complement in factors/marginalization.hpp). With window_size + 1 frames:
//   keyframe:     the oldest frame's pose and speed-bias and the landmarks anchored there are
//                 marginalized out of [prior, IMU(0,1), legs(0,1), their reprojections]; the
//                 slots then shift down by one (features re-anchored at frame 1 with
//                 T_world_cam0 of both frames);
//   non-keyframe: the second newest frame's blocks are marginalized out of the prior alone
//                 (its IMU interval is merged with the newest) and the newest takes its slot.
// The new prior's block addresses are mapped to where the values live after the slide.

#include <ceres/loss_function.h>

#include "walkvio/estimator/estimator_options.hpp"
#include "walkvio/estimator/feature_manager.hpp"
#include "walkvio/estimator/leg_terms.hpp"
#include "walkvio/estimator/sliding_window.hpp"

namespace walkvio::estimator {

/// What the marginalization needs besides the window: the options, the leg terms at the current
/// weight and the reprojection loss (not owned).
struct MarginalizationInputs {
  const EstimatorOptions& options;
  const LegTerms& legs;
  const ceres::LossFunction* reprojection_loss;
};

/// Once the window is full: marginalizes (when initialized) and slides, dropping the oldest frame
/// after a keyframe, else the second newest.
void marginalizeAndSlide(bool keyframe, bool initialized, SlidingWindow& window,
                         FeatureManager& features, const MarginalizationInputs& inputs);

/// The oldest frame's blocks into window.prior (addresses already those after slideOldest).
void marginalizeOldest(SlidingWindow& window, const FeatureManager& features,
                       const MarginalizationInputs& inputs);
/// The second newest frame's blocks out of window.prior (addresses those after
/// slideSecondNewest); nothing when the prior does not hold them.
void marginalizeSecondNewest(SlidingWindow& window, const EstimatorOptions& options);

/// Drops slot 0 from the window and the features (with depth bookkeeping when initialized).
void slideOldest(SlidingWindow& window, FeatureManager& features, bool initialized);
/// Merges the newest frame into the second newest, in the window and the features.
void slideSecondNewest(SlidingWindow& window, FeatureManager& features);

}  // namespace walkvio::estimator
