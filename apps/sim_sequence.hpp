#pragma once
// One simulated dataset written to a folder: the body of `walkvio sim`,
// shared with `walkvio bench`. Config and model files are found below dataDir() (command.hpp).

#include <cstdint>
#include <functional>
#include <string>

#include "walkvio/sim/dataset_writer.hpp"

namespace walkvio::apps {

/// Every `walkvio sim` flag, with its default.
struct SimOptions {
  std::string path;    ///< square, circle or figure8
  std::string motion;  ///< small, large or a motion profile YAML
  std::string out;     ///< sequence folder
  double seconds = 60.0;
  double speed = 0.4;  ///< commanded speed [m/s]
  std::uint64_t seed = 1;
  std::string robot = "anymal_c";
  bool no_images = false;
  std::string config;  ///< sensor config YAML overriding config/sim/sensors.yaml
  bool slip = false;
  int blur = 0;  ///< poses averaged over the exposure; 0: the sensor config's
  bool noise_free = false;
  bool force = false;            ///< replace a non-empty output folder
  std::int64_t world_seed = -1;  ///< < 0: derived from seed
  int png_compression = 1;
};

/// Generates the sequence into o.out, logging a start and an end line. progress (may be empty)
/// gets the fraction written, in [0, 1]. Throws InvalidArgument for a bad name or an occupied
/// folder without force, ConfigError / ParseError for a bad config file.
sim::DatasetWriteSummary simulateSequence(const SimOptions& o,
                                         const std::function<void(double)>& progress);

}  // namespace walkvio::apps
