#pragma once
// Outlier rejection of frame-to-frame tracks: RANSAC on the fundamental matrix
// (cv::findFundamentalMat, FM_RANSAC) between the undistorted pixels of frame k-1 and frame k,
// u_und = (fx x + cx, fy y + cy) with (x, y) the undistorted normalised coordinates, so the
// threshold F_threshold is in pixels of an ideal camera with the left camera's intrinsics.

#include <opencv2/core.hpp>
#include <vector>

namespace walkvio::vision {

/// Inlier flags; all true when fewer than 8 pairs are given or no model is found.
std::vector<bool> fundamentalInliers(const std::vector<cv::Point2f>& undistorted_prev,
                                     const std::vector<cv::Point2f>& undistorted_cur,
                                     double threshold_px, double confidence);

}  // namespace walkvio::vision
