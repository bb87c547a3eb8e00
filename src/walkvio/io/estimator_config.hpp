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
// Only the keys present change the options passed in. Unknown or ill-typed keys throw
// walkvio::ConfigError naming the file and the (dotted) key.

#include <string>

#include "walkvio/estimator/estimator_options.hpp"
#include "walkvio/estimator/pipeline_options.hpp"
#include "walkvio/legs/contact_detector.hpp"
#include "walkvio/vision/tracker_options.hpp"

namespace walkvio::io {

/// Which settings a VINS-Fusion file gave explicitly (its extrinsics override the dataset's).
struct ConfigOverrides {
  bool T_body_cam0 = false;
  bool T_body_cam1 = false;
};

ConfigOverrides loadEstimatorConfig(const std::string& path, estimator::EstimatorOptions& options,
                                    vision::TrackerOptions& tracker,
                                    legs::ContactOptions* contact = nullptr,
                                    estimator::PipelineOptions* pipeline = nullptr);

}  // namespace walkvio::io
