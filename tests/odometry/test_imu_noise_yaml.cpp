// imu0/sensor.yaml noise reading: malformed files are errors naming the file.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../support/fixtures.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/odometry/imu_noise_yaml.hpp"

namespace walkvio::odometry {
namespace {

namespace fs = std::filesystem;

TEST(ReadEurocImuNoise, AFileThatIsNotAMapIsAParseError) {
  // Found by fuzzing: a scalar document made yaml-cpp throw BadSubscript out of the reader.
  const fs::path path = testing::makeTempDir("imu_noise") / "sensor.yaml";
  std::ofstream(path) << "just a scalar\n";
  try {
    readEurocImuNoise(path.string());
    ADD_FAILURE() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path.string());
  }
}

}  // namespace
}  // namespace walkvio::odometry
