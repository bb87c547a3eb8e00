#include "walkvio/odometry/imu_noise_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "walkvio/core/errors.hpp"
#include "walkvio/io/opencv_yaml.hpp"

namespace walkvio::odometry {

std::optional<imu::ImuNoise> readEurocImuNoise(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  const YAML::Node root = io::loadOpenCvYaml(path);
  const auto get = [&](const char* key) {
    const YAML::Node n = root[key];
    if (!n) throw ConfigError(path, key, "missing");
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(path, key, "not a number");
    }
  };
  imu::ImuNoise noise;
  noise.gyro_noise_density = get("gyroscope_noise_density");
  noise.gyro_random_walk = get("gyroscope_random_walk");
  noise.accel_noise_density = get("accelerometer_noise_density");
  noise.accel_random_walk = get("accelerometer_random_walk");
  return noise;
}

}  // namespace walkvio::odometry
