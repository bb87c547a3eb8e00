#pragma once
// One estimator run: a measurement source (the calibration, the IMU, leg and
// image streams) is fed in time order to the estimator in the requested mode, and the trajectory and
// per-frame statistics are collected. `walkvio run` and `walkvio bench` call it on dataset folders;
// the ROS module (src/walkvio/ros) builds the same MeasurementSource from a bag, so the run loop
// is shared and this module knows nothing of ROS.
//
// The modes are presets of the Config (mode.hpp).

#include <functional>
#include <string>
#include <vector>

#include "walkvio/core/types.hpp"
#include "walkvio/odometry/config.hpp"
#include "walkvio/odometry/dataset_folder.hpp"
#include "walkvio/odometry/measurement_source.hpp"
#include "walkvio/odometry/mode.hpp"
#include "walkvio/odometry/vio_pipeline.hpp"

namespace walkvio::odometry {

struct RunRequest {
  std::string dataset;  ///< dataset folder (with mav0/) or a mav0 folder
  RunMode mode = RunMode::kVio;
  std::string config;        ///< estimator config file (ours or VINS-Fusion's); empty: defaults
  std::string robot_config;  ///< robot YAML; empty: config/robots/<leg0 robot_model>.yaml
  std::string data_dir;      ///< folder holding config/ (for robot_config lookup)
  double max_seconds = -1.0;                 ///< stop after this much data; <= 0: all
  bool threaded = false;  ///< front end and estimator in two threads (or config pipeline.threaded)
  /// Frames decoded ahead by a reader thread (FramePrefetcher); 0: decoded in the run's thread.
  std::size_t prefetch_frames = 4;
  std::function<void(double)> on_progress;   ///< fraction of the data processed, in [0, 1]
};

struct RunOutput {
  std::vector<StampedPose> trajectory;  ///< body pose in world at each estimated frame
  std::vector<PipelineFrame> frames;
  int resets = 0;
  double wall_s = 0.0;  ///< processing wall time
  double data_s = 0.0;  ///< duration of the data processed
};

/// The settings of a run: the defaults, the source's calibration and IMU noise (zero densities:
/// the defaults), then request.config (ours or VINS-Fusion's), then the mode's preset and
/// request.threaded, then the source's encoder noise. The ROS node builds its estimator from the
/// same Config.
Config runConfig(const MeasurementSource& source, const RunRequest& request);

/// Runs the estimator over a source (request.dataset is not read). Throws InvalidArgument for a
/// mode the source cannot serve, ConfigError / ParseError for a bad request.config.
RunOutput runMeasurements(const MeasurementSource& source, const RunRequest& request);

/// readDatasetFolder + runMeasurements. Throws ParseError / ConfigError naming the file for
/// unreadable input, InvalidArgument for a mode the data cannot serve (e.g. vio on a sequence
/// without cameras).
RunOutput runDataset(const RunRequest& request);

}  // namespace walkvio::odometry
