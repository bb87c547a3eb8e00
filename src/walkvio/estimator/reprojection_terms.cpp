// Reprojection factors of the window's tracks and their errors at the current states (see
// reprojection_terms.hpp).
#include "walkvio/estimator/reprojection_terms.hpp"

namespace walkvio::estimator {

FeatureObservationPair makePair(const FeatureFrameObservation& anchor,
                                const FeatureFrameObservation& obs, bool right,
                                const Eigen::Matrix2d& sqrt_info) {
  FeatureObservationPair pair;
  pair.x_i = anchor.x_left;
  pair.velocity_i = anchor.velocity_left;
  pair.td_i_s = anchor.td_s;
  pair.x_j = right ? obs.x_right : obs.x_left;
  pair.velocity_j = right ? obs.velocity_right : obs.velocity_left;
  pair.td_j_s = obs.td_s;
  pair.sqrt_information = sqrt_info;
  return pair;
}

std::optional<ReprojectionTerm> reprojectionTerm(const FeatureFrameObservation& anchor,
                                                 const FeatureFrameObservation& obs,
                                                 bool in_anchor_frame,
                                                 const Eigen::Matrix2d& sqrt_info,
                                                 double huber_delta, const ReprojectionBlocks& b) {
  ReprojectionTerm term;
  if (!in_anchor_frame && obs.stereo) {
    term.cost = std::make_unique<ReprojectionTwoFrameStereoFactor>(
        makePair(anchor, obs, false, sqrt_info), makePair(anchor, obs, true, sqrt_info),
        huber_delta);
    term.robust = false;
    term.blocks = {b.pose_anchor, b.pose_observing, b.T_body_cam0,
                   b.T_body_cam1, b.inverse_depth,  b.td};
    term.num_blocks = 6;
  } else if (!in_anchor_frame) {
    term.cost =
        std::make_unique<ReprojectionTwoFrameOneCamFactor>(makePair(anchor, obs, false, sqrt_info));
    term.blocks = {b.pose_anchor, b.pose_observing, b.T_body_cam0, b.inverse_depth, b.td};
    term.num_blocks = 5;
  } else if (obs.stereo) {
    term.cost =
        std::make_unique<ReprojectionOneFrameTwoCamFactor>(makePair(anchor, obs, true, sqrt_info));
    term.blocks = {b.T_body_cam0, b.T_body_cam1, b.inverse_depth, b.td};
    term.num_blocks = 4;
  } else {
    return std::nullopt;
  }
  return term;
}

std::vector<std::optional<double>> reprojectionErrorsPx(const FeatureTrack& track,
                                                        const SlidingWindow& window,
                                                        double focal_length_px) {
  // Every observation but the anchor's left one, at the current states; nullopt: behind the camera.
  const WindowState& w = window.frames;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Se3 T_b_c0 = w.T_body_cam_of(0), T_b_c1 = w.T_body_cam_of(1);
  const int a = track.anchor_frame;
  const FeatureFrameObservation& anchor = track.observations.front();
  std::vector<std::optional<double>> errors;
  Eigen::Vector2d r;
  for (std::size_t k = 0; k < track.observations.size(); ++k) {
    const FeatureFrameObservation& obs = track.observations[k];
    const int j = a + static_cast<int>(k);
    for (const bool right : {false, true}) {
      if ((right && !obs.stereo) || (!right && k == 0)) continue;
      if (reprojectionResidual(makePair(anchor, obs, right, I), w.T_world_body(a),
                               w.T_world_body(j), T_b_c0, right ? T_b_c1 : T_b_c0,
                               1.0 / track.depth_m, w.td[0], &r)) {
        errors.emplace_back(r.norm() * focal_length_px);
      } else {
        errors.emplace_back(std::nullopt);
      }
    }
  }
  return errors;
}

bool projectsInAllViews(const FeatureTrack& track, const SlidingWindow& window,
                        double focal_length_px) {
  for (const auto& e : reprojectionErrorsPx(track, window, focal_length_px)) {
    if (!e) return false;
  }
  return true;
}

void rejectOutliers(FeatureManager& features, const SlidingWindow& window, int min_observations,
                    double focal_length_px, double outlier_px) {
  for (auto& [id, track] : features.features()) {
    if (track.failed || track.depth_m <= 0.0 ||
        static_cast<int>(track.observations.size()) < min_observations) {
      continue;
    }
    const auto errors = reprojectionErrorsPx(track, window, focal_length_px);
    double error_sum = 0.0;
    for (const auto& e : errors) error_sum += e ? *e : 1e3;  // 1e3 px: behind the camera
    if (!errors.empty() && error_sum / static_cast<double>(errors.size()) > outlier_px) {
      track.failed = true;
    }
  }
}

}  // namespace walkvio::estimator
