#pragma once
// Shared set-up of the generator tests: a GeneratorConfig from the repository's robot and motion
// profile configs.

#include <filesystem>
#include <string>

#include "walkvio/odometry/robot_config_yaml.hpp"
#include "walkvio/sim/generator.hpp"
#include "walkvio/sim/motion_profile_yaml.hpp"

namespace walkvio::sim::testing {

inline std::filesystem::path sourceDir() { return WALKVIO_SOURCE_DIR; }

inline GeneratorConfig testConfig(const std::string& path, const std::string& motion,
                                  double seconds, bool images, std::uint64_t seed = 1) {
  GeneratorConfig c;
  c.seed = seed;
  c.duration_s = seconds;
  c.path.shape = parsePathShape(path);
  c.motion_name = motion;
  c.motion =
      sim::loadMotionProfile((sourceDir() / "config/sim" / ("motion_" + motion + ".yaml")).string());
  c.robot = odometry::loadRobotConfig((sourceDir() / "config/robots/anymal_c.yaml").string());
  c.sensors.camera.enabled = images;
  return c;
}

}  // namespace walkvio::sim::testing
