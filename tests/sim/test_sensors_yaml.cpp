// Sensor config YAML: defaults file, round trip, errors naming the key.
#include <gtest/gtest.h>

#include <filesystem>

#include "walkvio/core/errors.hpp"
#include "walkvio/sim/sim_config_yaml.hpp"

namespace walkvio::sim {
namespace {

void expectEqual(const sim::SensorConfig& a, const sim::SensorConfig& b) {
  // The YAML text holds every field; equal text <=> equal configs.
  EXPECT_EQ(sensorConfigYaml(a), sensorConfigYaml(b));
}

TEST(SensorConfigYaml, ShippedFileEqualsTheBuiltInDefaults) {
  const std::filesystem::path file =
      std::filesystem::path(WALKVIO_SOURCE_DIR) / "config/sim/sensors.yaml";
  expectEqual(loadSensorConfig(file.string()), sim::SensorConfig{});
}

TEST(SensorConfigYaml, RoundTripsEveryField) {
  sim::SensorConfig c;
  c.camera.enabled = false;
  c.camera.p_base_cam0_m = {0.1, 0.2, 0.30000000000000004};
  c.camera.blur_samples = 7;
  c.imu.rate_hz = 200.0;
  c.imu.accel_noise_density = 1.0 / 3.0;
  c.imu.gyro_bias_initial_rad_s = {1e-17, -2.5, 3.0};
  c.imu.vibration.amplitude_m_s2 = 2.25;
  c.encoders.position_noise_rad = 0.0005;
  c.ground_truth.rate_hz = 100.0;
  c.start_time_ns = 42;
  const sim::SensorConfig back = parseSensorConfig(sensorConfigYaml(c), "text");
  expectEqual(back, c);
  EXPECT_EQ(back.imu.accel_noise_density, 1.0 / 3.0);
  EXPECT_EQ(back.camera.p_base_cam0_m.z(), 0.30000000000000004);
}

TEST(SensorConfigYaml, MissingKeysKeepTheBaseValues) {
  sim::SensorConfig base;
  base.imu.rate_hz = 400.0;
  const sim::SensorConfig c = parseSensorConfig("camera: {rate_hz: 30}\n", "text", base);
  EXPECT_EQ(c.camera.rate_hz, 30.0);
  EXPECT_EQ(c.imu.rate_hz, 400.0);
  EXPECT_EQ(c.camera.width_px, 640);
}

TEST(SensorConfigYaml, ErrorsNameTheFileAndKey) {
  try {
    parseSensorConfig("imu:\n  vibration: {amplitud_m_s2: 1}\n", "my.yaml");
    FAIL() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "imu.vibration.amplitud_m_s2");
    EXPECT_NE(std::string(e.what()).find("my.yaml"), std::string::npos);
  }
  try {
    parseSensorConfig("camera: {p_base_cam0_m: [1, 2]}\n", "my.yaml");
    FAIL() << "short vector accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "camera.p_base_cam0_m");
  }
  try {
    parseSensorConfig("encoders: {rate_hz: fast}\n", "my.yaml");
    FAIL() << "text accepted as a number";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "encoders.rate_hz");
  }
  EXPECT_THROW(parseSensorConfig("camera: [1, 2\n", "my.yaml"), ParseError);
  EXPECT_THROW(loadSensorConfig("/nonexistent/sensors.yaml"), ParseError);
}

}  // namespace
}  // namespace walkvio::sim
