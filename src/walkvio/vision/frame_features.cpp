#include "walkvio/vision/frame_features.hpp"

#include <limits>

namespace walkvio::vision {

FrameFeatures FrameFeatures::blind(TimeNs t_ns) {
  FrameFeatures frame;
  frame.t_ns = t_ns;
  frame.mean_pixel_motion = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  return frame;
}

std::string toString(FrameStatus status) {
  switch (status) {
    case FrameStatus::kOk:
      return "ok";
    case FrameStatus::kNotProvided:
      return "no image given";
    case FrameStatus::kEmptyImage:
      return "empty image";
    case FrameStatus::kWrongImageType:
      return "wrong image type (need 8-bit grey or colour)";
    case FrameStatus::kWrongImageSize:
      return "image size differs from the calibration";
    case FrameStatus::kStampNotIncreasing:
      return "stamp not after the previous frame";
    case FrameStatus::kFrozenImage:
      return "frozen image (equal to the previous frame)";
  }
  return "unknown";
}

}  // namespace walkvio::vision
