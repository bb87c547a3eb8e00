#pragma once
// Debug image of one frame: the left image with every feature drawn as a circle coloured from
// red (new) to blue (tracked for saturate_length frames or more) and a line to its position in
// frame k-1; if a right image is given, it is placed to the right with the stereo matches in green.

#include <opencv2/core.hpp>

#include "walkvio/vision/frame_features.hpp"

namespace walkvio::vision {

/// BGR image (left, or left | right); an empty left image gives an empty result.
cv::Mat drawTracks(const FrameFeatures& frame, const cv::Mat& left,
                   const cv::Mat& right = cv::Mat(), int saturate_length = 20);

}  // namespace walkvio::vision
