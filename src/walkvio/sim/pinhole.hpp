#pragma once
// The simulator's cameras: ideal pinholes of the vision module's camera model (no distortion;
// the CameraIntrinsics defaults are the D435i-like simulated camera, 640 x 480, f = 385.75 px).
// Camera frame x right, y down, z forward; pixel centres at integers:
//   u = fx x / z + cx,   v = fy y / z + cy   (vision/camera_model.hpp).

#include "walkvio/vision/camera_model.hpp"

namespace walkvio::sim {

/// Intrinsics of a simulated camera; its model must be vision::DistortionModel::kNone.
using PinholeCamera = vision::CameraIntrinsics;

}  // namespace walkvio::sim
