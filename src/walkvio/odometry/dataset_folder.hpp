#pragma once
// A dataset folder (EuRoC/ASL layout with mav0/cam0, cam1, imu0, leg0) as a MeasurementSource.

#include <string>

#include "walkvio/odometry/measurement_source.hpp"

namespace walkvio::odometry {

/// What a reader reads: cameras and legs only when the run uses them (a vio run does not need
/// a robot config, a leg-inertial run no images).
struct SourceOptions {
  bool cameras = true;
  bool legs = true;
  std::string robot_config;  ///< robot YAML; empty: config/robots/<leg0 robot_model>.yaml
  std::string data_dir;      ///< folder holding config/ (for robot_config lookup)
};

/// The mav0 folder of `dataset` (a folder with mav0/, or a mav0 folder holding imu0/). Throws
/// ParseError otherwise.
std::string mav0Folder(const std::string& dataset);

/// Reads a dataset folder (with mav0/, or a mav0 folder). Images are listed, not loaded.
/// Throws ParseError / ConfigError naming the file for unreadable input, InvalidArgument when
/// requested cameras or legs are absent.
MeasurementSource readDatasetFolder(const std::string& dataset, const SourceOptions& options);

/// The robot config a dataset's leg0/sensor.yaml names: `explicit_path` if not empty, else
/// <data_dir>/config/robots/<stem of robot_model>.yaml. `origin` names the sensor.yaml in errors.
std::string robotConfigPathFor(const std::string& explicit_path, const std::string& robot_model,
                               const std::string& data_dir, const std::string& origin);

}  // namespace walkvio::odometry
