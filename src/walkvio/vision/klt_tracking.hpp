#pragma once
// Pyramidal Lucas-Kanade tracking (cv::calcOpticalFlowPyrLK) with a forward-backward check:
// a point p tracked forward to q is kept if q lies inside the image (border_px) and, with
// flow_back, if q tracked back (search started at p, flow_back_pyramid_levels levels, as
// VINS-Fusion does) lands within flow_back_threshold of p.
// trackKltPredicted runs two passes: points with a predicted position q0 start there on a shallow
// pyramid (a good guess needs no coarse levels); the others, and the predicted points that fail,
// start at their own pixel on the full pyramid.
// The back-track starting at p is cheap but biased: a forward search that converged on a wrong
// patch passes it whenever the back-track does not move away from p, so a prediction far off
// inside the image can yield a wrong kOk track (RANSAC and the stereo check catch most).

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "walkvio/vision/tracker_options.hpp"

namespace walkvio::vision {

/// Image pyramid with gradients, built once per image and shared by every KLT call on it.
struct ImagePyramid {
  std::vector<cv::Mat> levels;
  cv::Size size;
};

/// Builds the pyramid of a grey image into `pyramid`, reusing its buffers when the size matches
/// (no allocation per frame).
void buildPyramid(const cv::Mat& gray, const TrackerOptions& options, ImagePyramid& pyramid);

enum class KltOutcome : std::uint8_t { kOk, kLost, kFlowBack };

struct KltResult {
  std::vector<cv::Point2f> points;  ///< tracked positions in `to` (valid where kOk)
  std::vector<KltOutcome> outcome;  ///< per input point
};

/// Tracks points_from from image `from` into image `to`. The search starts at the same pixel, or
/// at initial_guess[i] if given; max_level < 0 uses options.pyramid_levels.
KltResult trackKlt(const ImagePyramid& from, const ImagePyramid& to,
                   const std::vector<cv::Point2f>& points_from, const TrackerOptions& options,
                   const std::vector<cv::Point2f>* initial_guess = nullptr, int max_level = -1);

/// Two-pass tracking: where has_prediction[i], the search starts at predicted[i] with
/// predicted_levels pyramid levels (clamped to options.pyramid_levels); the rest, and the
/// predicted points that fail (any outcome but kOk), start at points_from[i] on the full pyramid.
/// predicted and has_prediction have the size of points_from.
KltResult trackKltPredicted(const ImagePyramid& from, const ImagePyramid& to,
                            const std::vector<cv::Point2f>& points_from,
                            const std::vector<cv::Point2f>& predicted,
                            const std::vector<bool>& has_prediction, int predicted_levels,
                            const TrackerOptions& options);

}  // namespace walkvio::vision
