// libFuzzer target: robot config YAML (odometry::loadRobotConfig) and mav0/body.yaml transforms
// (odometry::readBodyTransform). A transform that was read is rigid.
#include <cmath>

#include "fuzz_input.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/odometry/robot_config_yaml.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  walkvio::fuzz::quietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walkvio;
  const std::string path = fuzz::writeInput("robot.yaml", data, size);
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS({
    const legs::RobotConfig config = odometry::loadRobotConfig(path);
    fuzz::require(std::abs(config.T_body_base.quaternion().norm() - 1.0) < 1e-5,
                  "T_body_base not rigid");
  })
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS({
    const std::optional<Se3> T = odometry::readBodyTransform(path, "T_body_base");
    fuzz::require(!T || std::abs(T->quaternion().norm() - 1.0) < 1e-5, "body transform not rigid");
  })
  return 0;
}
