#pragma once
// Shi-Tomasi detection under a minimum-distance mask (design 2.1). Existing tracks claim a disc of
// radius min_dist in order of decreasing track length; a track inside the disc of a longer one is
// dropped, so long tracks keep priority. New corners are detected only outside all discs.
//
// CornerDetector is cv::goodFeaturesToTrack (min-eigenvalue corners) step for step, with the
// same output, but keeps its buffers from call to call: goodFeaturesToTrack allocates several
// image-sized buffers per call, and the page faults of those fresh allocations cost more than the
// detection itself on the machines we measured (docs/frontend.md). Steps:
//   lambda_min(x) = smaller eigenvalue of the block_size x block_size gradient covariance;
//   keep x where mask(x) != 0, lambda_min(x) > quality_level * max_mask(lambda_min) and x is a
//   3x3 local maximum (1 px image border excluded); take them strongest first (ties: larger
//   row-major index first), dropping any within min_dist of one already taken.

#include <opencv2/core.hpp>
#include <vector>

#include "walkvio/vision/tracker_options.hpp"

namespace walkvio::vision {

/// Fills mask (CV_8UC1, 255 = free) of the given size and returns, per point, whether it keeps
/// its place. Ties in track length go to the earlier point.
std::vector<bool> applyMinDistanceMask(const std::vector<cv::Point2f>& points,
                                       const std::vector<int>& track_lengths, int min_dist,
                                       const cv::Size& size, cv::Mat& mask);

class CornerDetector {
 public:
  /// Up to max_count corners of a grey image where mask is non-zero (an empty mask allows every
  /// pixel), at least options.min_dist apart. Empty for max_count <= 0.
  std::vector<cv::Point2f> detect(const cv::Mat& gray, const cv::Mat& mask, int max_count,
                                  const TrackerOptions& options);

 private:
  struct Candidate {
    float strength;
    int index;  // row-major pixel index
  };
  cv::Mat eig_, dilated_, selected_, positive_;
  std::vector<cv::Point> locations_;
  std::vector<Candidate> candidates_;
  std::vector<std::vector<cv::Point2f>> grid_;
};

}  // namespace walkvio::vision
