#include "walkvio/odometry/imu_noise_yaml.hpp"

#include <filesystem>

#include "walkvio/io/sensor_yaml_keys.hpp"
#include "walkvio/io/yaml_reader.hpp"

namespace walkvio::odometry {

std::optional<imu::ImuNoise> readEurocImuNoise(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  const io::YamlNode root = io::YamlNode::loadOpenCvFile(path);
  namespace key = io::sensor_yaml;
  imu::ImuNoise noise;
  noise.gyro_noise_density = root.get<double>(key::kGyroNoiseDensity);
  noise.gyro_random_walk = root.get<double>(key::kGyroRandomWalk);
  noise.accel_noise_density = root.get<double>(key::kAccelNoiseDensity);
  noise.accel_random_walk = root.get<double>(key::kAccelRandomWalk);
  return noise;
}

}  // namespace walkvio::odometry
