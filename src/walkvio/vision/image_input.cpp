#include "walkvio/vision/image_input.hpp"

#include <opencv2/imgproc.hpp>

namespace walkvio::vision {

FrameStatus checkImage(const cv::Mat& image, int width, int height) {
  if (image.empty()) return FrameStatus::kEmptyImage;
  if (image.depth() != CV_8U || image.dims != 2 ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)) {
    return FrameStatus::kWrongImageType;
  }
  if (image.cols != width || image.rows != height) return FrameStatus::kWrongImageSize;
  return FrameStatus::kOk;
}

cv::Mat toGray(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat gray;
  cv::cvtColor(image, gray, image.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  return gray;
}

}  // namespace walkvio::vision
