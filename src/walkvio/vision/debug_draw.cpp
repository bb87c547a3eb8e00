#include "walkvio/vision/debug_draw.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace walkvio::vision {
namespace {

cv::Mat toBgr(const cv::Mat& image) {
  cv::Mat bgr;
  if (image.channels() == 1) {
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  } else {
    bgr = image.clone();
  }
  return bgr;
}

cv::Point toPoint(const Eigen::Vector2d& p) { return {cvRound(p.x()), cvRound(p.y())}; }

}  // namespace

cv::Mat drawTracks(const FrameFeatures& frame, const cv::Mat& left, const cv::Mat& right,
                   int saturate_length) {
  if (left.empty() || left.depth() != CV_8U) return cv::Mat();
  const cv::Mat left_bgr = toBgr(left);
  const bool with_right = !right.empty() && right.depth() == CV_8U && right.rows == left.rows;
  cv::Mat canvas;
  if (with_right) {
    cv::hconcat(left_bgr, toBgr(right), canvas);
  } else {
    canvas = left_bgr;
  }
  const double saturate = std::max(1, saturate_length);
  for (const FeatureObservation& f : frame.features) {
    const double a = std::min(1.0, (f.track_length - 1) / saturate);
    const cv::Scalar colour(255.0 * a, 0.0, 255.0 * (1.0 - a));
    if (f.track_length > 1) {
      cv::line(canvas, toPoint(f.uv_left_prev), toPoint(f.uv_left), cv::Scalar(0, 255, 255), 1);
    }
    cv::circle(canvas, toPoint(f.uv_left), 2, colour, 2);
    if (with_right && f.has_right) {
      const Eigen::Vector2d shifted = f.uv_right + Eigen::Vector2d(left.cols, 0.0);
      cv::circle(canvas, toPoint(shifted), 2, cv::Scalar(0, 255, 0), 2);
    }
  }
  return canvas;
}

}  // namespace walkvio::vision
