#pragma once
// Shi-Tomasi corner strength of an 8-bit grey image, computed only on chosen rectangles
// (the detector evaluates only the free part of its mask). As cv::cornerMinEigenVal
// with aperture 3: per pixel x
//   g = (g_x, g_y) = 3x3 Sobel derivatives (reflect-101 border), in integer grey levels;
//   M(x) = sum over the block_size x block_size box around x of [g_x^2, g_x g_y; g_x g_y, g_y^2]
//          (reflect-101 border);
//   lambda_min(x) = s^2 ((a + c) - sqrt((a - c)^2 + b^2)), a = M_11 / 2, b = M_12, c = M_22 / 2,
//          s = 1 / (4 block_size 255) (cv::cornerMinEigenVal's derivative scale), clamped at 0
//          (M is positive semi-definite; rounding can give -1e-12 on a straight edge).
// Products and box sums are exact in float for block_size 3 (|g| <= 1020, sums < 2^24), and every
// pixel is computed with the same operations wherever its rectangle lies, so overlapping
// rectangles agree bit for bit. The values agree with cv::cornerMinEigenVal to float rounding
// (about 1e-6 of the largest value, tested); unlike it, no buffer is allocated per call.

#include <opencv2/core.hpp>
#include <vector>

namespace walkvio::vision {

class CornerStrengthMap {
 public:
  /// Starts on a new CV_8UC1 image (kept by reference until the next call); block_size odd >= 3.
  void setImage(const cv::Mat& gray, int block_size);

  /// Writes lambda_min of every pixel of `rect` (clipped to the image) into map(); other pixels
  /// keep whatever they held.
  void compute(const cv::Rect& rect);

  /// CV_32FC1, the image's size.
  const cv::Mat& map() const { return map_; }

 private:
  /// Sobel products xx_, xy_, yy_ on `clipped` grown by block_size / 2 (reflect-101 border).
  void gradientProducts(const cv::Rect& clipped);
  /// Horizontal box sums hxx_, hxy_, hyy_ of the products, one row per grown row.
  void horizontalBoxSums(const cv::Rect& clipped);
  /// Vertical box sums of the horizontal ones and lambda_min into map() over `clipped`.
  void verticalBoxSumsAndMinEigen(const cv::Rect& clipped);

  cv::Mat gray_;
  cv::Mat map_;
  int block_size_ = 3;
  float scale2_ = 0.0f;  // s^2
  // Per rectangle, rows of the rectangle grown by block_size / 2: products, then box sums.
  std::vector<float> xx_, xy_, yy_, hxx_, hxy_, hyy_, a_, b_, c_;
};

}  // namespace walkvio::vision
