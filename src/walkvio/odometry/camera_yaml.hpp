#pragma once
// Camera calibration files -> walkvio::vision::CameraCalibration.
//
// Both are read with yaml-cpp after the OpenCV "%YAML:1.0" first line is checked and blanked
// (io::loadOpenCvYaml).
// EuRoC / ASL sensor.yaml:
//   T_BS: {cols: 4, rows: 4, data: [16 numbers, row major]}    T_body_cam (sensor S in body B)
//   rate_hz, resolution: [width, height], camera_model: pinhole,
//   intrinsics: [fu, fv, cu, cv], distortion_model: radial-tangential | equidistant,
//   distortion_coefficients: [k1, k2, p1, p2] or [k1, k2, k3, k4]
// VINS-Fusion (camodocal) calibration:
//   model_type: PINHOLE | KANNALA_BRANDT, camera_name, image_width, image_height,
//   PINHOLE:        distortion_parameters {k1, k2, p1, p2}, projection_parameters {fx, fy, cx, cy}
//   KANNALA_BRANDT: projection_parameters {k2, k3, k4, k5, mu, mv, u0, v0}
//     (camodocal's k2..k5 are the equidistant k1..k4; mu, mv, u0, v0 are fx, fy, cx, cy).
//   These files hold no extrinsics: T_body_cam stays empty.

#include <string>

#include "walkvio/vision/camera_model.hpp"

namespace walkvio::odometry {

/// Reads a EuRoC sensor.yaml; the camera name is the parent folder's name (e.g. "cam0").
/// Throws walkvio::ParseError (unreadable file, YAML syntax) or walkvio::ConfigError naming the
/// file and the key (missing, wrong type or size, unknown model, T_BS not a rigid transform).
vision::CameraCalibration readEurocCameraYaml(const std::string& path);

/// Reads a VINS-Fusion camera calibration file. Same errors as readEurocCameraYaml.
vision::CameraCalibration readVinsCameraYaml(const std::string& path);

}  // namespace walkvio::odometry
