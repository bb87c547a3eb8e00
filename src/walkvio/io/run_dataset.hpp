#pragma once
// One estimator run over a dataset folder (design sections 5, 6): reads the sensors, feeds them in
// time order to the estimator in the requested mode and collects the trajectory and per-frame
// statistics. `walkvio run` and `walkvio bench` both call it.
//
// Modes (the paper's three systems plus a camera-less one):
//   vio           stereo-inertial (VINS-Fusion baseline)
//   vio-leg       + leg kinematic factors with a fixed weight (the paper's second baseline)
//   walk-vio      + leg factors weighted by Gamma from the walking motion (the paper's method)
//   leg-inertial  IMU and leg factors only; images are ignored or absent

#include <functional>
#include <string>
#include <vector>

#include "walkvio/core/types.hpp"
#include "walkvio/estimator/vio_pipeline.hpp"

namespace walkvio::io {

enum class RunMode { kVio, kVioLeg, kWalkVio, kLegInertial };
std::string toString(RunMode mode);
/// "vio", "vio-leg", "walk-vio", "leg-inertial"; throws InvalidArgument otherwise.
RunMode runModeFromString(const std::string& name);
/// The modes that use leg data.
inline bool usesLegs(RunMode mode) { return mode != RunMode::kVio; }

struct RunRequest {
  std::string dataset;  ///< dataset folder (with mav0/) or a mav0 folder
  RunMode mode = RunMode::kVio;
  std::string config;        ///< estimator config file (ours or VINS-Fusion's); empty: defaults
  std::string robot_config;  ///< robot YAML; empty: config/robots/<leg0 robot_model>.yaml
  std::string data_dir;      ///< folder holding config/ (for robot_config lookup)
  double max_seconds = -1.0;                 ///< stop after this much data; <= 0: all
  std::function<void(double)> on_progress;   ///< fraction of the data processed, in [0, 1]
};

struct RunOutput {
  std::vector<StampedPose> trajectory;  ///< body pose in world at each estimated frame
  std::vector<estimator::PipelineFrame> frames;
  int resets = 0;
  double wall_s = 0.0;  ///< processing wall time
  double data_s = 0.0;  ///< duration of the data processed
};

/// Throws ParseError / ConfigError naming the file for unreadable input, InvalidArgument for a
/// mode the data cannot serve (e.g. vio on a sequence without cameras).
RunOutput runDataset(const RunRequest& request);

}  // namespace walkvio::io
