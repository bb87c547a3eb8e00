#pragma once
// Shi-Tomasi detection under a minimum-distance mask. Existing tracks claim a disc of
// radius min_dist in order of decreasing track length; a track inside the disc of a longer one is
// dropped, so long tracks keep priority. New corners are detected only outside all discs.
//
// CornerDetector computes what cv::goodFeaturesToTrack (min-eigenvalue corners) computes, but
// keeps its buffers from call to call (goodFeaturesToTrack allocates several image-sized buffers
// per call, whose page faults cost more than the detection itself on the machines we measured,
// docs/frontend.md) and evaluates only where the mask is free:
//   lambda_min(x) = smaller eigenvalue of the block_size x block_size gradient covariance;
//   keep x where mask(x) != 0, lambda_min(x) > quality_level * max_mask(lambda_min) and x is a
//   3x3 local maximum (1 px image border excluded); take them strongest first (ties: larger
//   row-major index first), dropping any within min_dist of one already taken.
// The free area (about a fifth of the image once max_cnt features are tracked) is covered by
// rectangles: bands of kBandRows rows, split into runs of columns holding free pixels (runs less
// than kMergeGapPx apart merged). lambda_min comes from CornerStrengthMap on those rectangles grown
// by one pixel (equal to cv::cornerMinEigenVal to float rounding, and the same bits wherever a
// rectangle lies), so the corners are those of goodFeaturesToTrack unless two candidates' strengths
// differ by less than that rounding.

#include <opencv2/core.hpp>
#include <vector>

#include "walkvio/vision/corner_strength.hpp"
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
  static constexpr int kBandRows = 16;
  static constexpr int kMergeGapPx = 8;
  struct Candidate {
    float strength;
    int index;  // row-major pixel index
  };
  /// Fills regions_ with rectangles covering every free pixel (the whole image without a mask).
  void findFreeRegions(const cv::Mat& mask, const cv::Size& size);
  /// Fills candidates_ with the free local maxima of lambda_min over regions_; returns the
  /// largest lambda_min over the free pixels.
  float findCandidates(const cv::Mat& gray, const cv::Mat& mask, const TrackerOptions& options);
  /// Takes up to max_count candidates, strongest first, at least min_dist apart (grid_ check).
  std::vector<cv::Point2f> selectCorners(int max_count, int min_dist, int cols, int rows);
  /// True when pixel (x, y) is at least min_dist from every corner in the 3x3 grid_ cells around
  /// its cell (cx, cy).
  bool farFromCorners(int x, int y, int cx, int cy, int grid_w, int grid_h, float min_dist2) const;

  CornerStrengthMap strength_;  // lambda_min, valid on the regions grown by one pixel
  std::vector<unsigned char> column_free_, all_free_, flags_;
  std::vector<cv::Rect> regions_;
  std::vector<Candidate> candidates_;
  std::vector<std::vector<cv::Point2f>> grid_;
};

}  // namespace walkvio::vision
