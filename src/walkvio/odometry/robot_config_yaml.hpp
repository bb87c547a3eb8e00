#pragma once
// Robot config YAML (config/robots/*.yaml) -> walkvio::legs::RobotConfig.
//
// Keys (docs/legs.md): urdf, base_link, legs {LF, RF, LH, RH: {joints: [3 names], foot_link}},
// joint_order, T_body_base ({translation: [x, y, z], quaternion_wxyz: [w, x, y, z]} or
// {rows: 4, cols: 4, data: [16 numbers, row major]}), foot_point_in_foot_link, foot_radius_m,
// encoder_noise_rad. body = IMU frame; T_body_base maps base coordinates to body coordinates.

#include <optional>
#include <string>

#include "walkvio/legs/robot_config.hpp"

namespace walkvio::odometry {

/// Reads a robot config. A relative `urdf` path is resolved against the YAML file's folder.
/// Throws walkvio::ParseError (unreadable file, YAML syntax, with the line) or
/// walkvio::ConfigError naming the file and the key (missing, unknown or ill-typed keys).
legs::RobotConfig loadRobotConfig(const std::string& yaml_path);

/// A transform of a dataset's mav0/body.yaml (e.g. "T_body_base", in either form above); nullopt
/// if the file or the key does not exist. Throws as loadRobotConfig for a malformed value.
std::optional<Se3> readBodyTransform(const std::string& body_yaml, const std::string& key);

}  // namespace walkvio::odometry
