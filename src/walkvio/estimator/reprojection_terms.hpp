#pragma once
// The reprojection terms of the window's feature tracks (factors/reprojection_factor.hpp):
// which factor an observation of a track gets and on which blocks, and the reprojection errors
// of a track at the current states for the behind-camera check and the outlier rejection.
// A track is anchored at its first observation (window slot anchor_frame, left camera) with
// inverse depth lambda; its k-th observation is in slot anchor_frame + k. The information is
// sqrt_info = focal / sigma_px I on the normalized image plane.

#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "walkvio/estimator/factors/reprojection_factor.hpp"
#include "walkvio/estimator/feature_manager.hpp"
#include "walkvio/estimator/sliding_window.hpp"

namespace walkvio::estimator {

/// The pair (anchor's left observation, obs in its left or right camera) of a factor.
FeatureObservationPair makePair(const FeatureFrameObservation& anchor,
                                const FeatureFrameObservation& obs, bool right,
                                const Eigen::Matrix2d& sqrt_info);

/// The window blocks an observation's reprojection factor can touch.
struct ReprojectionBlocks {
  double* pose_anchor;
  double* pose_observing;
  double* T_body_cam0;
  double* T_body_cam1;
  double* inverse_depth;
  double* td;
};

/// The reprojection factor of one observation of a track and its blocks, in the factor's order;
/// `robust`: under the reprojection Huber loss (the stereo block has its kernels inside).
struct ReprojectionTerm {
  std::unique_ptr<ceres::CostFunction> cost;
  bool robust = true;
  std::array<double*, 6> blocks{};
  int num_blocks = 0;
};

/// Observation `obs` of a track anchored at `anchor`; `in_anchor_frame` when both are the same
/// frame, which gives a factor only for a stereo observation (left-right).
std::optional<ReprojectionTerm> reprojectionTerm(const FeatureFrameObservation& anchor,
                                                 const FeatureFrameObservation& obs,
                                                 bool in_anchor_frame,
                                                 const Eigen::Matrix2d& sqrt_info,
                                                 double huber_delta, const ReprojectionBlocks& b);

/// Reprojection error [px] of each observation (anchor left excluded) at the window's current
/// states; nullopt: behind the camera.
std::vector<std::optional<double>> reprojectionErrorsPx(const FeatureTrack& track,
                                                        const SlidingWindow& window,
                                                        double focal_length_px);

/// Every observation of the track projects in front of its camera at the current states.
bool projectsInAllViews(const FeatureTrack& track, const SlidingWindow& window,
                        double focal_length_px);

/// Marks failed the tracks (with min_observations or more) whose mean reprojection error exceeds
/// outlier_px (an observation behind the camera counts 1000 px).
void rejectOutliers(FeatureManager& features, const SlidingWindow& window, int min_observations,
                    double focal_length_px, double outlier_px);

}  // namespace walkvio::estimator
