#pragma once
// Estimator and front-end configuration files (`walkvio run --config FILE`), in two formats:
//  - ours (config/estimator.yaml documents every key with its default): sections `estimator`
//    (EstimatorOptions, with sub-sections solver, keyframe, failure), `imu` (noise densities,
//    overriding the dataset's imu0/sensor.yaml), `tracker` (TrackerOptions), `legs` and
//    `pipeline` (PipelineOptions: `threaded`);
//  - VINS-Fusion's (OpenCV's YAML dialect, "%YAML:1.0" first line, read with yaml-cpp through
//    io::loadOpenCvYaml), so its users can start from theirs:
//    max_cnt, min_dist, F_threshold, flow_back, equalize, max_solver_time, max_num_iterations,
//    keyframe_parallax, acc_n, gyr_n, acc_w, gyr_w, g_norm, use_imu, estimate_extrinsic, estimate_td, td,
//    body_T_cam0, body_T_cam1; its ROS, output and calibration-file keys are accepted and ignored.
// Both are read with io::YamlNode. Only the keys present change the Config the file is read over;
// a key set to null / ~ (or left empty) keeps its value, with a warning naming the file, line and
// key. Unknown, ill-typed or non-finite values throw walkvio::ConfigError naming the file, the
// (dotted) key and the line.

#include <string>

#include "walkvio/odometry/config.hpp"

namespace walkvio::odometry {

/// True when the file's first line is an OpenCV "%YAML" directive (a VINS-Fusion config).
/// Throws ParseError when the file cannot be opened.
bool isVinsConfig(const std::string& path);

/// `base` with the settings of the file at `path` (ours or VINS-Fusion's) applied.
Config loadConfig(const std::string& path, const Config& base = Config{});

}  // namespace walkvio::odometry
