#pragma once
// Checks and conversions of the images fed to the tracker: the tracker works on 8-bit grey
// images of the calibrated size; colour images are converted, anything else is refused with a
// status (never an exception or a crash).

#include <opencv2/core.hpp>

#include "walkvio/vision/frame_features.hpp"

namespace walkvio::vision {

/// kOk, kEmptyImage, kWrongImageType (not CV_8U with 1, 3 or 4 channels) or kWrongImageSize.
FrameStatus checkImage(const cv::Mat& image, int width, int height);

/// The image as CV_8UC1 (BGR / BGRA converted to grey; a grey image is returned as is, shared).
/// Requires checkImage(image, ...) == kOk.
cv::Mat toGray(const cv::Mat& image);

}  // namespace walkvio::vision
