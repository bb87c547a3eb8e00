#include "walkvio/vision/outlier_rejection.hpp"

#include <opencv2/calib3d.hpp>

namespace walkvio::vision {

std::vector<bool> fundamentalInliers(const std::vector<cv::Point2f>& undistorted_prev,
                                     const std::vector<cv::Point2f>& undistorted_cur,
                                     double threshold_px, double confidence) {
  constexpr std::size_t kMinPairs = 8;
  std::vector<bool> inlier(undistorted_prev.size(), true);
  if (undistorted_prev.size() < kMinPairs || undistorted_prev.size() != undistorted_cur.size()) {
    return inlier;
  }
  std::vector<unsigned char> mask;
  const cv::Mat F = cv::findFundamentalMat(undistorted_prev, undistorted_cur, cv::FM_RANSAC,
                                           threshold_px, confidence, mask);
  if (F.empty() || mask.size() != inlier.size()) return inlier;
  for (std::size_t i = 0; i < mask.size(); ++i) inlier[i] = mask[i] != 0;
  return inlier;
}

}  // namespace walkvio::vision
