#include "walkvio/vision/feature_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/vision/image_input.hpp"
#include "walkvio/vision/outlier_rejection.hpp"
#include "walkvio/vision/stereo_geometry.hpp"

namespace walkvio::vision {
namespace {

void require(bool condition, const std::string& what) {
  if (!condition) throw InvalidArgument("feature tracker options: " + what);
}

void validate(const TrackerOptions& o) {
  require(o.max_cnt > 0, "max_cnt must be > 0");
  require(o.min_dist >= 0, "min_dist must be >= 0");
  require(o.quality_level > 0.0 && o.quality_level < 1.0, "quality_level must be in (0, 1)");
  require(o.block_size >= 3 && o.block_size % 2 == 1, "block_size must be odd and >= 3");
  require(o.pyramid_levels >= 0 && o.pyramid_levels <= 8, "pyramid_levels must be in 0..8");
  require(o.window_size >= 5 && o.window_size % 2 == 1, "window_size must be odd and >= 5");
  require(o.klt_max_iterations > 0, "klt_max_iterations must be > 0");
  require(o.klt_epsilon > 0.0, "klt_epsilon must be > 0");
  require(o.flow_back_threshold > 0.0, "flow_back_threshold must be > 0");
  require(o.flow_back_pyramid_levels >= 0, "flow_back_pyramid_levels must be >= 0");
  require(o.predicted_levels >= 0, "predicted_levels must be >= 0");
  require(o.border_px >= 0, "border_px must be >= 0");
  require(o.F_threshold > 0.0, "F_threshold must be > 0");
  require(o.ransac_confidence > 0.0 && o.ransac_confidence < 1.0,
          "ransac_confidence must be in (0, 1)");
  require(o.clahe_clip_limit > 0.0, "clahe_clip_limit must be > 0");
  require(o.clahe_tile_grid > 0, "clahe_tile_grid must be > 0");
  require(o.stereo_max_vertical_px > 0.0, "stereo_max_vertical_px must be > 0");
  require(o.stereo_predicted_levels >= -1, "stereo_predicted_levels must be >= -1");
  require(std::isfinite(o.stereo_min_disparity_px), "stereo_min_disparity_px must be finite");
  require(o.max_track_gap_s > 0.0, "max_track_gap_s must be > 0");
}

Eigen::Vector2d toEigen(const cv::Point2f& p) {
  return {static_cast<double>(p.x), static_cast<double>(p.y)};
}

cv::Point2f toCv(const Eigen::Vector2d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

/// Mean pixel motion d_k over the features tracked from frame k-1 (track length >= 2).
void setMeanPixelMotion(const std::vector<FeatureObservation>& observations, FrameFeatures& frame) {
  Eigen::Vector2d motion_sum = Eigen::Vector2d::Zero();
  for (const FeatureObservation& obs : observations) {
    if (obs.track_length < 2) continue;
    motion_sum += obs.uv_left - obs.uv_left_prev;
    ++frame.num_motion_features;
  }
  if (frame.num_motion_features > 0) {
    frame.mean_pixel_motion = motion_sum / static_cast<double>(frame.num_motion_features);
  }
}

}  // namespace

FeatureTracker::FeatureTracker(const TrackerOptions& options, const CameraModel& left_camera)
    : options_(options), left_camera_(left_camera) {
  validate(options_);
  clahe_ = cv::createCLAHE(options_.clahe_clip_limit,
                           cv::Size(options_.clahe_tile_grid, options_.clahe_tile_grid));
}

FeatureTracker::FeatureTracker(const TrackerOptions& options, const CameraModel& left_camera,
                               const CameraModel& right_camera, const Se3& T_cam0_cam1)
    : FeatureTracker(options, left_camera) {
  if (!(T_cam0_cam1.translation().x() > 0.0)) {
    throw InvalidArgument(
        "feature tracker: the right camera must sit at +x of the left (T_cam0_cam1.t.x > 0)");
  }
  right_camera_ = right_camera;
  R_cam0_cam1_ = T_cam0_cam1.rotation();
}

void FeatureTracker::reset() {
  tracks_.clear();
  prev_pyramid_.levels.clear();
  prev_t_ns_.reset();
}

cv::Mat FeatureTracker::prepare(const cv::Mat& image, cv::Mat& buffer) {
  const cv::Mat gray = toGray(image);
  if (!options_.equalize) return gray;
  clahe_->apply(gray, buffer);
  return buffer;
}

KltResult FeatureTracker::temporalKlt(const ImagePyramid& pyramid,
                                      const Eigen::Matrix3d* R_cam_cur_prev) const {
  std::vector<cv::Point2f> points_prev;
  points_prev.reserve(tracks_.size());
  for (const Track& t : tracks_) points_prev.push_back(t.uv);
  KltResult klt;
  if (R_cam_cur_prev == nullptr) {
    klt = trackKlt(prev_pyramid_, pyramid, points_prev, options_);
  } else {
    // A feature whose rotated ray leaves the image is lost: searching for it from its previous
    // pixel would only find a wrong match.
    std::vector<cv::Point2f> from, predicted;
    std::vector<std::size_t> in_view;
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      const Eigen::Vector3d ray(tracks_[i].xy.x(), tracks_[i].xy.y(), 1.0);
      const auto uv = left_camera_.project(*R_cam_cur_prev * ray);
      if (!uv || !left_camera_.inImage(*uv, options_.border_px)) continue;
      from.push_back(points_prev[i]);
      predicted.push_back(toCv(*uv));
      in_view.push_back(i);
    }
    const KltResult r = trackKltPredicted(prev_pyramid_, pyramid, from, predicted,
                                          std::vector<bool>(from.size(), true),
                                          options_.predicted_levels, options_);
    klt.points.assign(tracks_.size(), cv::Point2f());
    klt.outcome.assign(tracks_.size(), KltOutcome::kLost);
    for (std::size_t j = 0; j < in_view.size(); ++j) {
      klt.points[in_view[j]] = r.points[j];
      klt.outcome[in_view[j]] = r.outcome[j];
    }
  }
  return klt;
}

std::vector<bool> FeatureTracker::ransacInliers(const std::vector<Track>& tracked,
                                                const std::vector<std::size_t>& source) const {
  std::vector<cv::Point2f> und_prev, und_cur;
  for (std::size_t j = 0; j < tracked.size(); ++j) {
    und_prev.push_back(toCv(left_camera_.undistortedPixel(tracks_[source[j]].xy)));
    und_cur.push_back(toCv(left_camera_.undistortedPixel(tracked[j].xy)));
  }
  return fundamentalInliers(und_prev, und_cur, options_.F_threshold, options_.ransac_confidence);
}

std::vector<FeatureTracker::Track> FeatureTracker::trackTemporal(
    const ImagePyramid& pyramid, const Eigen::Matrix3d* R_cam_cur_prev, double dt_s,
    std::vector<FeatureObservation>& observations, TrackerStats& stats) const {
  std::vector<Track> tracked;
  if (tracks_.empty() || prev_pyramid_.levels.empty()) return tracked;

  const KltResult klt = temporalKlt(pyramid, R_cam_cur_prev);

  std::vector<std::size_t> source;  // index into tracks_ of each tracked entry
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (klt.outcome[i] == KltOutcome::kFlowBack) {
      ++stats.num_rejected_flow_back;
      continue;
    }
    const auto xy = klt.outcome[i] == KltOutcome::kOk
                        ? left_camera_.pixelToNormalized(toEigen(klt.points[i]))
                        : std::nullopt;
    if (!xy) {
      ++stats.num_lost_klt;
      continue;
    }
    Track t = tracks_[i];  // keeps has_right / xy_right of frame k-1 for the right velocity
    t.length += 1;
    t.uv = klt.points[i];
    t.xy = *xy;
    tracked.push_back(t);
    source.push_back(i);
  }

  std::vector<bool> inlier(tracked.size(), true);
  if (options_.ransac) inlier = ransacInliers(tracked, source);

  std::vector<Track> kept;
  for (std::size_t j = 0; j < tracked.size(); ++j) {
    if (!inlier[j]) {
      ++stats.num_rejected_ransac;
      continue;
    }
    const Track& prev = tracks_[source[j]];
    FeatureObservation obs;
    obs.id = tracked[j].id;
    obs.track_length = tracked[j].length;
    obs.uv_left = toEigen(tracked[j].uv);
    obs.xy_left = tracked[j].xy;
    obs.uv_left_prev = toEigen(prev.uv);
    obs.velocity_left = (tracked[j].xy - prev.xy) / dt_s;
    observations.push_back(obs);
    kept.push_back(tracked[j]);
  }
  return kept;
}

void FeatureTracker::matchStereo(const ImagePyramid& left_pyramid,
                                 const ImagePyramid& right_pyramid, double dt_s,
                                 std::vector<Track>& tracks,
                                 std::vector<FeatureObservation>& observations,
                                 TrackerStats& stats) const {
  // Features matched at k-1 start at their previous disparity on a shallow pyramid; the others,
  // and their failures, start at the left pixel on the full pyramid.
  std::vector<cv::Point2f> from(tracks.size()), guess(tracks.size());
  std::vector<bool> predicted(tracks.size(), false);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    from[i] = tracks[i].uv;
    guess[i] = tracks[i].uv + tracks[i].disparity;
    predicted[i] =
        tracks[i].has_right && tracks[i].length > 1 && options_.stereo_predicted_levels >= 0;
  }
  const KltResult klt = trackKltPredicted(left_pyramid, right_pyramid, from, guess, predicted,
                                          options_.stereo_predicted_levels, options_);
  const std::vector<KltOutcome>& outcome = klt.outcome;
  const std::vector<cv::Point2f>& uv_right = klt.points;

  const auto& K0 = left_camera_.intrinsics();
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    Track& t = tracks[i];
    const bool had_right = t.has_right && t.length > 1;
    const Eigen::Vector2d xy_right_prev = t.xy_right;
    t.has_right = false;
    if (outcome[i] == KltOutcome::kFlowBack) {
      ++stats.num_rejected_stereo_flow_back;
      continue;
    }
    if (outcome[i] != KltOutcome::kOk) continue;
    const auto xy_right = right_camera_->pixelToNormalized(toEigen(uv_right[i]));
    if (!xy_right) continue;
    const auto disparity = rotatedDisparityPx(t.xy, *xy_right, R_cam0_cam1_, K0.fx, K0.fy);
    if (!disparity || disparity->x() < options_.stereo_min_disparity_px ||
        std::abs(disparity->y()) > options_.stereo_max_vertical_px) {
      ++stats.num_rejected_stereo_check;
      continue;
    }
    t.has_right = true;
    t.xy_right = *xy_right;
    t.disparity = uv_right[i] - t.uv;
    FeatureObservation& obs = observations[i];
    obs.has_right = true;
    obs.uv_right = toEigen(uv_right[i]);
    obs.xy_right = *xy_right;
    if (had_right) obs.velocity_right = (*xy_right - xy_right_prev) / dt_s;
    ++stats.num_stereo;
  }
}

FrameFeatures FeatureTracker::track(TimeNs t_ns, const cv::Mat& left, const cv::Mat& right) {
  return process(t_ns, left, right, nullptr);
}

FrameFeatures FeatureTracker::track(TimeNs t_ns, const cv::Mat& left, const cv::Mat& right,
                                    const Eigen::Matrix3d& R_cam_cur_prev) {
  return process(t_ns, left, right, &R_cam_cur_prev);
}

bool FeatureTracker::isFrozen(const cv::Mat& gray) const {
  return !prev_pyramid_.levels.empty() && prev_pyramid_.levels[0].size() == gray.size() &&
         cv::norm(gray, prev_pyramid_.levels[0], cv::NORM_INF) == 0.0;
}

void FeatureTracker::applyMinDistance(const cv::Size& size, std::vector<Track>& tracks,
                                      std::vector<FeatureObservation>& observations,
                                      TrackerStats& stats) {
  std::vector<cv::Point2f> points;
  std::vector<int> lengths;
  for (const Track& t : tracks) {
    points.push_back(t.uv);
    lengths.push_back(t.length);
  }
  const std::vector<bool> keep =
      applyMinDistanceMask(points, lengths, options_.min_dist, size, mask_);
  std::vector<Track> spaced;
  std::vector<FeatureObservation> spaced_observations;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    if (!keep[i]) {
      ++stats.num_rejected_mask;
      continue;
    }
    spaced.push_back(tracks[i]);
    spaced_observations.push_back(observations[i]);
  }
  tracks = std::move(spaced);
  observations = std::move(spaced_observations);
}

void FeatureTracker::addNewFeatures(const cv::Mat& gray, std::vector<Track>& tracks,
                                    std::vector<FeatureObservation>& observations,
                                    TrackerStats& stats) {
  const int wanted = options_.max_cnt - static_cast<int>(tracks.size());
  for (const cv::Point2f& corner : detector_.detect(gray, mask_, wanted, options_)) {
    const auto xy = left_camera_.pixelToNormalized(toEigen(corner));
    if (!xy) continue;
    Track t;
    t.id = next_id_++;
    t.uv = corner;
    t.xy = *xy;
    FeatureObservation obs;
    obs.id = t.id;
    obs.uv_left = toEigen(corner);
    obs.xy_left = *xy;
    obs.uv_left_prev = obs.uv_left;
    tracks.push_back(t);
    observations.push_back(obs);
    ++stats.num_detected;
  }
}

FrameFeatures FeatureTracker::process(TimeNs t_ns, const cv::Mat& left, const cv::Mat& right,
                                      const Eigen::Matrix3d* R_cam_cur_prev) {
  FrameFeatures frame;
  frame.t_ns = t_ns;
  frame.status = checkImage(left, left_camera_.width(), left_camera_.height());
  if (frame.status != FrameStatus::kOk) return frame;
  if (prev_t_ns_ && t_ns <= *prev_t_ns_) {
    frame.status = FrameStatus::kStampNotIncreasing;
    return frame;
  }
  if (isStereo() && options_.stereo_track) {
    frame.right_status = checkImage(right, right_camera_->width(), right_camera_->height());
    if (frame.right_status != FrameStatus::kOk) {
      log::warn("frame at {} ns: right image not used ({}), no stereo matches", t_ns,
                toString(frame.right_status));
    }
  }

  const cv::Mat gray = prepare(left, left_buffer_);
  if (options_.detect_frozen && isFrozen(gray)) {
    frame.status = FrameStatus::kFrozenImage;
    return frame;
  }
  if (prev_t_ns_ && t_ns - *prev_t_ns_ > secondsToNs(options_.max_track_gap_s)) {
    tracks_.clear();
    prev_pyramid_.levels.clear();
  }
  ImagePyramid& pyramid = cur_pyramid_;
  buildPyramid(gray, options_, pyramid);
  const double dt_s = prev_t_ns_ ? nsToSeconds(t_ns - *prev_t_ns_) : 0.0;

  // 1-2: temporal tracking with forward-backward check and RANSAC.
  std::vector<FeatureObservation> observations;
  std::vector<Track> tracks =
      trackTemporal(pyramid, R_cam_cur_prev, dt_s, observations, frame.stats);

  // 3: minimum-distance mask (longer tracks first), then replenish.
  applyMinDistance(gray.size(), tracks, observations, frame.stats);
  frame.stats.num_tracked = static_cast<int>(tracks.size());

  addNewFeatures(gray, tracks, observations, frame.stats);

  // 4: mean pixel motion d_k over the features tracked from frame k-1.
  setMeanPixelMotion(observations, frame);

  // 5: stereo matching.
  if (frame.right_status == FrameStatus::kOk) {
    buildPyramid(prepare(right, right_buffer_), options_, right_pyramid_);
    matchStereo(pyramid, right_pyramid_, dt_s, tracks, observations, frame.stats);
  } else {
    for (Track& t : tracks) t.has_right = false;
  }

  frame.features = std::move(observations);
  tracks_ = std::move(tracks);
  std::swap(prev_pyramid_, cur_pyramid_);
  prev_t_ns_ = t_ns;
  return frame;
}

}  // namespace walkvio::vision
