#pragma once
// Synthetic test images: band-limited random texture (Gaussian-blurred noise at two scales,
// fixed seed) and exact sub-pixel shifts of it, so the true motion of every point is known.

#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace walkvio::vision::testing {

/// A CV_32FC1 texture of the given size with values in about 0..255.
inline cv::Mat randomTexture(const cv::Size& size, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat fine(size, CV_32FC1), coarse(size, CV_32FC1);
  rng.fill(fine, cv::RNG::NORMAL, 0.0, 1.0);
  rng.fill(coarse, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(fine, fine, cv::Size(0, 0), 1.6);
  cv::GaussianBlur(coarse, coarse, cv::Size(0, 0), 5.0);
  cv::Mat texture = fine / 0.18 + coarse / 0.06;  // both scales at a similar contrast
  cv::normalize(texture, texture, 0.0, 255.0, cv::NORM_MINMAX);
  return texture;
}

/// The window of `texture` at top-left `offset` (sub-pixel), as mono8: content at texture pixel
/// p appears at p - offset, so moving the offset by -d moves the content by +d. Bilinear
/// interpolation in float (cv::warpAffine would quantise the offset to 1/32 px).
inline cv::Mat window(const cv::Mat& texture, const cv::Point2d& offset, const cv::Size& size) {
  const int x0 = static_cast<int>(std::floor(offset.x));
  const int y0 = static_cast<int>(std::floor(offset.y));
  const double ax = offset.x - x0;
  const double ay = offset.y - y0;
  CV_Assert(x0 >= 0 && y0 >= 0 && x0 + size.width + 1 <= texture.cols &&
            y0 + size.height + 1 <= texture.rows);
  const auto crop = [&](int dx, int dy) {
    return texture(cv::Rect(x0 + dx, y0 + dy, size.width, size.height));
  };
  const cv::Mat blend = (1.0 - ax) * (1.0 - ay) * crop(0, 0) + ax * (1.0 - ay) * crop(1, 0) +
                        (1.0 - ax) * ay * crop(0, 1) + ax * ay * crop(1, 1);
  cv::Mat mono;
  blend.convertTo(mono, CV_8UC1);
  return mono;
}

}  // namespace walkvio::vision::testing
