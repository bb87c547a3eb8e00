#pragma once
// Continuous-time IMU noise model (Kalibr / EuRoC sensor.yaml conventions).

namespace walkvio::imu {

struct ImuNoise {
  double accel_noise_density = 2.0e-3;  ///< white accelerometer noise [m/s^2/sqrt(Hz)]
  double gyro_noise_density = 1.7e-4;   ///< white gyroscope noise [rad/s/sqrt(Hz)]
  double accel_random_walk = 3.0e-3;    ///< accelerometer bias random walk [m/s^3/sqrt(Hz)]
  double gyro_random_walk = 2.0e-5;     ///< gyroscope bias random walk [rad/s^2/sqrt(Hz)]
  /// Sample intervals longer than this are gaps (dropped samples): the motion inside is unknown,
  /// so the interval gets the uncertainty of an unknown mean acceleration / angular rate error.
  double max_sample_gap_s = 0.05;
  double gap_accel_sigma = 2.0;  ///< [m/s^2] unknown acceleration over a gap
  double gap_gyro_sigma = 0.5;   ///< [rad/s] unknown angular rate over a gap
};

}  // namespace walkvio::imu
