#pragma once
// Every setting of one odometry run: the estimator (solver, keyframes, failure detection, leg
// factors and their weight), the visual front end, contact detection and the pipeline threads.
// A default-constructed Config is the default configuration: each default is written once, as
// the member initializer of the option struct that holds it (estimator_options.hpp,
// tracker_options.hpp, contact_detector.hpp, pipeline_options.hpp); config/estimator.yaml
// documents every key with exactly these values (tests/odometry/test_config_defaults.cpp).
//
// A run's Config is built in one order (run_dataset.hpp, runConfig): the defaults, then the
// data's calibration and IMU noise, then a config file (config_loader.hpp), then the mode's
// preset (mode.hpp), then the data's encoder noise.

#include "walkvio/estimator/estimator_options.hpp"
#include "walkvio/legs/contact_detector.hpp"
#include "walkvio/odometry/pipeline_options.hpp"
#include "walkvio/vision/tracker_options.hpp"

namespace walkvio::odometry {

struct Config {
  estimator::EstimatorOptions estimator;  ///< sections estimator, imu and legs of the file
  vision::TrackerOptions tracker;         ///< section tracker
  legs::ContactOptions contact;           ///< section legs.contact
  PipelineOptions pipeline;               ///< section pipeline
};

}  // namespace walkvio::odometry
