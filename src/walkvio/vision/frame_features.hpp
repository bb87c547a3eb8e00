#pragma once
// What the front end hands the estimator for one stereo frame k: every feature with its
// persistent id, pixel and undistorted normalised coordinates (x, y) = (X/Z, Y/Z) in the left
// camera and, if matched, in the right camera, its velocity in normalised coordinates per second
// (zero in the frame that detected it), and the frame's mean pixel motion:
//   d_k = 1/M sum_i (u_k,i - u_k-1,i, v_k,i - v_k-1,i)
// over the M features tracked from frame k-1 to frame k in the left image (raw pixels).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "walkvio/core/time.hpp"

namespace walkvio::vision {

/// Outcome of feeding an image to the tracker.
enum class FrameStatus {
  kOk,
  kNotProvided,         ///< no right image given (mono frame)
  kEmptyImage,          ///< empty cv::Mat (e.g. a missing file)
  kWrongImageType,      ///< not 8-bit with 1, 3 or 4 channels
  kWrongImageSize,      ///< size differs from the camera calibration
  kStampNotIncreasing,  ///< stamp <= the previous accepted frame's stamp
  kFrozenImage,         ///< left image identical to the previous accepted one (stuck camera)
};

std::string toString(FrameStatus status);

struct FeatureObservation {
  std::uint64_t id = 0;                                      ///< persistent over the track
  int track_length = 1;                                      ///< frames seen, this one included
  Eigen::Vector2d uv_left = Eigen::Vector2d::Zero();         ///< [px] left image
  Eigen::Vector2d xy_left = Eigen::Vector2d::Zero();         ///< undistorted normalised, left
  Eigen::Vector2d velocity_left = Eigen::Vector2d::Zero();   ///< [1/s] d(xy_left)/dt
  Eigen::Vector2d uv_left_prev = Eigen::Vector2d::Zero();    ///< [px] in frame k-1 (if tracked)
  bool has_right = false;                                    ///< matched in the right image
  Eigen::Vector2d uv_right = Eigen::Vector2d::Zero();        ///< [px] right image
  Eigen::Vector2d xy_right = Eigen::Vector2d::Zero();        ///< undistorted normalised, right
  Eigen::Vector2d velocity_right = Eigen::Vector2d::Zero();  ///< [1/s], zero unless matched at k-1
};

/// Counts of one frame's stages, for diagnostics and the stats output.
struct TrackerStats {
  int num_tracked = 0;   ///< tracks carried from frame k-1 after all checks
  int num_lost_klt = 0;  ///< KLT failed or left the image
  int num_rejected_flow_back = 0;
  int num_rejected_ransac = 0;
  int num_rejected_mask = 0;  ///< dropped for crowding a longer track (min_dist)
  int num_detected = 0;       ///< new features
  int num_stereo = 0;         ///< matched in the right image
  int num_rejected_stereo_flow_back = 0;
  int num_rejected_stereo_check = 0;  ///< disparity / vertical disparity sanity check
};

struct FrameFeatures {
  TimeNs t_ns = 0;
  FrameStatus status = FrameStatus::kOk;  ///< left image; features are empty unless kOk
  FrameStatus right_status = FrameStatus::kNotProvided;
  std::vector<FeatureObservation> features;                     ///< sorted by id
  Eigen::Vector2d mean_pixel_motion = Eigen::Vector2d::Zero();  ///< d_k [px]
  int num_motion_features = 0;  ///< M, the features d_k averages over
  TrackerStats stats;

  /// A frame without image features at t_ns (no camera, or its image refused): d_k is NaN, so
  /// the walking-motion PCA leaves it out.
  static FrameFeatures blind(TimeNs t_ns);
};

}  // namespace walkvio::vision
