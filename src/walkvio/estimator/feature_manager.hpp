#pragma once
// The features of the sliding window (VINS-Fusion's FeatureManager, restated): for each feature id
// the window frame it was first seen in (its anchor), its observations in consecutive frames, and
// its depth in the anchor's left camera. Window frames are indices 0 .. newest.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "walkvio/core/se3.hpp"
#include "walkvio/vision/frame_features.hpp"

namespace walkvio::estimator {

struct FeatureFrameObservation {
  Eigen::Vector3d x_left;   ///< normalized, z = 1
  Eigen::Vector3d x_right;  ///< normalized, z = 1 (valid if stereo)
  Eigen::Vector2d velocity_left = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_right = Eigen::Vector2d::Zero();
  bool stereo = false;
  double td_s = 0.0;  ///< time offset when it was recorded
};

struct FeatureTrack {
  std::uint64_t id = 0;
  int anchor_frame = 0;  ///< window index of observations.front()
  std::vector<FeatureFrameObservation> observations;
  double depth_m = -1.0;  ///< in the anchor's left camera; <= 0: not triangulated
  bool failed = false;    ///< optimized depth turned negative or reprojection too large
  int endFrame() const { return anchor_frame + static_cast<int>(observations.size()) - 1; }
};

/// Window poses of the left/right cameras, used to triangulate: T_world_cam for each frame.
struct CameraPoses {
  std::vector<Se3> T_world_cam0;
  std::vector<Se3> T_world_cam1;
};

class FeatureManager {
 public:
  /// Adds the observations of window frame `frame` and tells whether it is a keyframe
  /// (parallax between the two previous frames, or weak tracking).
  bool addFrame(int frame, const vision::FrameFeatures& features, double td_s, double focal_px,
                double min_parallax_px, int min_tracked, int min_long_tracks);

  /// Triangulates every feature without depth from all its observations in the window, left and
  /// right images (multi-view linear DLT). Depths outside (0.1, max_depth) stay unset.
  void triangulate(const CameraPoses& poses, double max_depth_m);

  /// Removes window frame 0: features anchored there move their anchor to frame 1 with the depth
  /// re-expressed (T_world_cam0 of the old and new anchor given); single-observation ones vanish.
  void removeOldest(const Se3& T_world_cam_old, const Se3& T_world_cam_new);
  /// Removes frame 0 without depth bookkeeping (before initialization).
  void removeOldestUninitialized();
  /// Removes the second newest frame `frame` (the newest is frame + 1).
  void removeSecondNewest(int frame);

  /// Drops features marked failed.
  void removeFailures();
  void clear() { features_.clear(); }

  std::map<std::uint64_t, FeatureTrack>& features() { return features_; }
  const std::map<std::uint64_t, FeatureTrack>& features() const { return features_; }
  /// Features of the newest frame tracked from the previous one (last addFrame).
  int lastTrackedCount() const { return last_tracked_; }

 private:
  std::map<std::uint64_t, FeatureTrack> features_;
  int last_tracked_ = 0;
};

/// Linear (DLT) triangulation of a point seen at normalized x[k] by cameras T_world_cam[k]
/// (k >= 2 views); the point in world coordinates, nullopt when degenerate (at infinity).
std::optional<Eigen::Vector3d> triangulateViews(const std::vector<Se3>& T_world_cam,
                                                const std::vector<Eigen::Vector3d>& x);

}  // namespace walkvio::estimator
