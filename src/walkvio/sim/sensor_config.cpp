#include "walkvio/sim/sensor_config.hpp"

#include <cmath>
#include <string>

#include "walkvio/core/errors.hpp"

namespace walkvio::sim {

SensorConfig noiseFree(SensorConfig config) {
  config.camera.pixel_noise_std = 0.0;
  ImuConfig& imu = config.imu;
  imu.gyro_noise_density = 0.0;
  imu.accel_noise_density = 0.0;
  imu.gyro_random_walk = 0.0;
  imu.accel_random_walk = 0.0;
  imu.gyro_bias_initial_rad_s.setZero();
  imu.accel_bias_initial_m_s2.setZero();
  imu.vibration.amplitude_m_s2 = 0.0;
  config.encoders.position_noise_rad = 0.0;
  config.encoders.velocity_noise_rad_s = 0.0;
  config.encoders.foot_force_noise_N = 0.0;
  return config;
}

TimeNs periodNs(double rate_hz, const char* what) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw InvalidArgument(std::string(what) + ": rate must be positive, got " +
                          std::to_string(rate_hz));
  }
  const double period = 1e9 / rate_hz;
  const double rounded = std::round(period);
  if (std::abs(period - rounded) > 1e-3 || rounded < 1.0) {
    throw InvalidArgument(std::string(what) + ": rate " + std::to_string(rate_hz) +
                          " Hz has no whole-nanosecond period");
  }
  return static_cast<TimeNs>(rounded);
}

}  // namespace walkvio::sim
