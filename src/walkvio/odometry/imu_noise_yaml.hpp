#pragma once
// The IMU noise model of a Kalibr/EuRoC imu0/sensor.yaml (keys gyroscope_noise_density,
// gyroscope_random_walk, accelerometer_noise_density, accelerometer_random_walk) as imu::ImuNoise.

#include <optional>
#include <string>

#include "walkvio/imu/imu_noise.hpp"

namespace walkvio::odometry {

/// The noise densities of a Kalibr/EuRoC imu sensor.yaml; nullopt if the file does not exist.
/// Throws ConfigError naming file and key for a missing or ill-typed key.
std::optional<imu::ImuNoise> readEurocImuNoise(const std::string& yaml_path);

}  // namespace walkvio::odometry
