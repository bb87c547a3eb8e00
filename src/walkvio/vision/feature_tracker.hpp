#pragma once
// The visual front end, VINS-Fusion style. Per stereo frame k:
//  1. track the features of frame k-1 into the left image k with pyramidal KLT and the
//     forward-backward check (starting at rotation-predicted positions if a rotation is given);
//     drop those that leave the image;
//  2. reject outliers by RANSAC on the fundamental matrix (undistorted points), if enabled;
//  3. keep tracks at least min_dist apart, longer tracks first; detect Shi-Tomasi corners outside
//     the occupied discs until max_cnt features exist; new features get fresh ids;
//  4. undistort, compute velocities (x_k - x_k-1) / (t_k - t_k-1) and the mean pixel motion d_k;
//  5. match every feature into the right image (KLT left to right, forward-backward check,
//     disparity / vertical-disparity sanity check in the left camera's orientation).
// A frame with a bad left image, a stamp that does not increase or a left image identical to the
// previous one (frozen camera, TrackerOptions::detect_frozen) is refused with a status and leaves
// the tracker unchanged; a bad right image gives a left-only frame. After a gap of more than
// max_track_gap_s since the previous accepted frame the tracks are dropped and detected anew.
// Not thread safe: one tracker per camera stream.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

#include "walkvio/core/se3.hpp"
#include "walkvio/core/time.hpp"
#include "walkvio/vision/camera_model.hpp"
#include "walkvio/vision/feature_detection.hpp"
#include "walkvio/vision/frame_features.hpp"
#include "walkvio/vision/klt_tracking.hpp"
#include "walkvio/vision/tracker_options.hpp"

namespace walkvio::vision {

class FeatureTracker {
 public:
  /// Mono tracker (right images are ignored). Throws walkvio::InvalidArgument for bad options.
  FeatureTracker(const TrackerOptions& options, const CameraModel& left_camera);

  /// Stereo tracker; T_cam0_cam1 maps right-camera to left-camera coordinates and must place the
  /// right camera at +x of the left. Throws walkvio::InvalidArgument for bad options or rig.
  FeatureTracker(const TrackerOptions& options, const CameraModel& left_camera,
                 const CameraModel& right_camera, const Se3& T_cam0_cam1);

  /// Processes one frame; `right` may be empty for a left-only frame.
  FrameFeatures track(TimeNs t_ns, const cv::Mat& left, const cv::Mat& right = cv::Mat());

  /// As above, with a predicted rotation R_cam_cur_prev of the left camera from frame k-1 to
  /// frame k (e.g. integrated gyro: p_cur = R_cam_cur_prev p_prev): each feature's search in the
  /// left image starts at its rotated ray pi(R_cam_cur_prev (x, y, 1)) (far-point assumption) on
  /// options.predicted_levels pyramid levels, and failures retry unpredicted on the full pyramid.
  /// A feature whose rotated ray falls outside the image (border_px) counts as lost.
  FrameFeatures track(TimeNs t_ns, const cv::Mat& left, const cv::Mat& right,
                      const Eigen::Matrix3d& R_cam_cur_prev);

  /// Forgets every track and the previous frame; ids keep increasing.
  void reset();

  bool isStereo() const { return right_camera_.has_value(); }
  const TrackerOptions& options() const { return options_; }

 private:
  struct Track {
    std::uint64_t id = 0;
    int length = 1;
    cv::Point2f uv;
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();
    bool has_right = false;
    Eigen::Vector2d xy_right = Eigen::Vector2d::Zero();
    cv::Point2f disparity;  // uv_right - uv of the last stereo match
  };

  /// Grey (and CLAHE-equalised if enabled) view of an input image; `buffer` holds the result
  /// when a conversion is needed.
  cv::Mat prepare(const cv::Mat& image, cv::Mat& buffer);
  FrameFeatures process(TimeNs t_ns, const cv::Mat& left, const cv::Mat& right,
                        const Eigen::Matrix3d* R_cam_cur_prev);
  /// Tracks tracks_ into `pyramid` (starting at the rotated rays if R_cam_cur_prev is given);
  /// returns the survivors (uv, xy updated, length + 1) and fills observation fields that depend
  /// on frame k-1.
  std::vector<Track> trackTemporal(const ImagePyramid& pyramid,
                                   const Eigen::Matrix3d* R_cam_cur_prev, double dt_s,
                                   std::vector<FeatureObservation>& observations,
                                   TrackerStats& stats) const;
  /// KLT of every track of tracks_ from prev_pyramid_ into `pyramid`; with R_cam_cur_prev, from
  /// the rotated rays (a track whose ray leaves the image is kLost).
  KltResult temporalKlt(const ImagePyramid& pyramid, const Eigen::Matrix3d* R_cam_cur_prev) const;
  /// Fundamental-matrix RANSAC inliers among `tracked` (source: index into tracks_ of each).
  std::vector<bool> ransacInliers(const std::vector<Track>& tracked,
                                  const std::vector<std::size_t>& source) const;
  /// True when `gray` equals the previous frame's image pixel for pixel (a frozen camera).
  bool isFrozen(const cv::Mat& gray) const;
  /// Drops the tracks (and their observations) closer than min_dist to a longer track and fills
  /// mask_ for the detector.
  void applyMinDistance(const cv::Size& size, std::vector<Track>& tracks,
                        std::vector<FeatureObservation>& observations, TrackerStats& stats);
  /// Detects new corners where mask_ allows, up to max_cnt tracks in all, and starts their tracks.
  void addNewFeatures(const cv::Mat& gray, std::vector<Track>& tracks,
                      std::vector<FeatureObservation>& observations, TrackerStats& stats);
  void matchStereo(const ImagePyramid& left_pyramid, const ImagePyramid& right_pyramid, double dt_s,
                   std::vector<Track>& tracks, std::vector<FeatureObservation>& observations,
                   TrackerStats& stats) const;

  TrackerOptions options_;
  CameraModel left_camera_;
  std::optional<CameraModel> right_camera_;
  Eigen::Matrix3d R_cam0_cam1_ = Eigen::Matrix3d::Identity();
  cv::Ptr<cv::CLAHE> clahe_;
  // Buffers reused from frame to frame (no large allocation per frame).
  ImagePyramid prev_pyramid_;
  ImagePyramid cur_pyramid_;
  ImagePyramid right_pyramid_;
  cv::Mat left_buffer_, right_buffer_, mask_;
  CornerDetector detector_;
  std::optional<TimeNs> prev_t_ns_;
  std::vector<Track> tracks_;  // sorted by id
  std::uint64_t next_id_ = 0;
};

}  // namespace walkvio::vision
