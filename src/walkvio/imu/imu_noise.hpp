#pragma once
// Continuous-time IMU noise model (Kalibr / EuRoC sensor.yaml conventions).

namespace walkvio::imu {

struct ImuNoise {
  double accel_noise_density = 2.0e-3;  ///< white accelerometer noise [m/s^2/sqrt(Hz)]
  double gyro_noise_density = 1.7e-4;   ///< white gyroscope noise [rad/s/sqrt(Hz)]
  double accel_random_walk = 3.0e-3;    ///< accelerometer bias random walk [m/s^3/sqrt(Hz)]
  double gyro_random_walk = 2.0e-5;     ///< gyroscope bias random walk [rad/s^2/sqrt(Hz)]
};

}  // namespace walkvio::imu
