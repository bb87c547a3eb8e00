#pragma once
// Sensor config YAML of the generator (config/sim/sensors.yaml) <-> walkvio::sim::SensorConfig.
//
// Layout (every key optional; a missing key keeps the value of `base`; docs/sim.md lists them):
//   camera:  {enabled, width_px, height_px, fx_px, fy_px, cx_px, cy_px, rate_hz, baseline_m,
//             p_base_cam0_m: [x, y, z], pitch_down_deg, yaw_left_deg, roll_deg, exposure_s,
//             blur_samples, pixel_noise_std}
//   imu:     {rate_hz, min_internal_rate_hz, lowpass_cutoff_hz, lowpass_half_width_s,
//             gyro_noise_density, accel_noise_density, gyro_random_walk, accel_random_walk,
//             gyro_bias_initial_rad_s: [3], accel_bias_initial_m_s2: [3], gravity_m_s2,
//             vibration: {amplitude_m_s2, frequency_hz, decay_time_s, amplitude_jitter,
//                         lateral_ratio}}
//   encoders: {rate_hz, position_noise_rad, velocity_noise_rad_s, foot_force_noise_N}
//   ground_truth: {rate_hz}
//   start_time_ns: integer

#include <string>

#include "walkvio/sim/sensor_config.hpp"

namespace walkvio::sim {

/// Reads a sensor config file over `base`. Throws walkvio::ParseError (unreadable file, YAML
/// syntax with the line) or walkvio::ConfigError naming the file and the key (unknown key,
/// wrong type or size).
sim::SensorConfig loadSensorConfig(const std::string& yaml_path,
                                   const sim::SensorConfig& base = {});

/// Parses sensor config text (same rules; `name` is used in error messages).
sim::SensorConfig parseSensorConfig(const std::string& yaml_text, const std::string& name,
                                    const sim::SensorConfig& base = {});

/// Every field of `config` as YAML text in the layout above (reads back to the same values).
std::string sensorConfigYaml(const sim::SensorConfig& config);

}  // namespace walkvio::sim
