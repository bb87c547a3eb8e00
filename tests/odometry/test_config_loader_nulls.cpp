// `null`, `~` or an empty value in an estimator config (ours or VINS-Fusion's) is "unknown": the
// value the file is read over stays, and a warning names the file, the line and the key.

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "support/fixtures.hpp"
#include "support/log_capture.hpp"
#include "walkvio/odometry/config_loader.hpp"

namespace walkvio::odometry {
namespace {

using walkvio::testing::LogCapture;

std::string writeConfig(const std::string& name, const std::string& text) {
  const auto path = testing::makeTempDir("cfg_null_" + name) / name;
  std::ofstream(path) << text;
  return path.string();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ConfigLoaderNulls, OursKeepsTheDefaultAndWarns) {
  const std::string path =
      writeConfig("ours.yaml",
                  "estimator:\n"        // 1
                  "  window_size: ~\n"  // 2
                  "  solver: {max_num_iterations: null, max_solver_time_s: 0.04}\n"
                  "  failure: ~\n"                            // 4
                  "tracker:\n"                                // 5
                  "  max_cnt:\n"                              // 6
                  "  F_threshold: 2.0\n"                      // 7
                  "legs:\n"                                   // 8
                  "  weight: ~\n"                             // 9
                  "  loss: null\n"                            // 10
                  "  contact: {source: ~, force_on_N: 25}\n"  // 11
                  "pipeline: {threaded: ~}\n");               // 12
  Config base;
  base.estimator.window_size = 7;  // a value the file is read over stays
  LogCapture log;
  const Config config = loadConfig(path, base);
  const Config defaults;
  EXPECT_EQ(config.estimator.window_size, 7);
  EXPECT_EQ(config.estimator.solver.max_num_iterations,
            defaults.estimator.solver.max_num_iterations);
  EXPECT_EQ(config.estimator.solver.max_solver_time_s, 0.04);
  EXPECT_EQ(config.estimator.failure.lost_frames, defaults.estimator.failure.lost_frames);
  EXPECT_EQ(config.tracker.max_cnt, defaults.tracker.max_cnt);
  EXPECT_EQ(config.tracker.F_threshold, 2.0);
  EXPECT_EQ(config.estimator.legs.weight, defaults.estimator.legs.weight);
  EXPECT_EQ(config.estimator.legs.loss, defaults.estimator.legs.loss);
  EXPECT_EQ(config.contact.source, defaults.contact.source);
  EXPECT_EQ(config.contact.force_on_N, 25.0);
  EXPECT_EQ(config.pipeline.threaded, defaults.pipeline.threaded);
  const std::string warnings = log.text();
  for (const char* key : {"estimator.window_size", "estimator.solver.max_num_iterations",
                          "estimator.failure", "tracker.max_cnt", "legs.weight", "legs.loss",
                          "legs.contact.source", "pipeline.threaded"}) {
    EXPECT_TRUE(contains(warnings, path + ":")) << warnings;
    EXPECT_TRUE(contains(warnings, std::string("'") + key + "'")) << key << "\n" << warnings;
  }
  EXPECT_TRUE(contains(warnings, path + ":2: key 'estimator.window_size'")) << warnings;
  EXPECT_TRUE(contains(warnings, path + ":10: key 'legs.loss'")) << warnings;
  EXPECT_FALSE(contains(warnings, "F_threshold")) << warnings;
}

TEST(ConfigLoaderNulls, AnEmptyFileChangesNothing) {
  LogCapture log;
  const Config config = loadConfig(writeConfig("empty.yaml", "# no settings\n"));
  EXPECT_EQ(config.estimator.window_size, Config{}.estimator.window_size);
  EXPECT_EQ(log.text(), "");
}

TEST(ConfigLoaderNulls, VinsKeepsTheDefaultAndWarns) {
  const std::string path = writeConfig("vins.yaml",
                                       "%YAML:1.0\n"
                                       "max_cnt: ~\n"
                                       "td: null\n"
                                       "acc_n:\n"
                                       "body_T_cam0: ~\n"
                                       "min_dist: 20\n");
  LogCapture log;
  const Config config = loadConfig(path);
  const Config defaults;
  EXPECT_EQ(config.tracker.max_cnt, defaults.tracker.max_cnt);
  EXPECT_EQ(config.tracker.min_dist, 20);
  EXPECT_EQ(config.estimator.td_s, defaults.estimator.td_s);
  EXPECT_EQ(config.estimator.imu_noise.accel_noise_density,
            defaults.estimator.imu_noise.accel_noise_density);
  // An unknown density is not a VINS-Fusion density: our inflation stays on.
  EXPECT_EQ(config.estimator.accel_noise_inflation, defaults.estimator.accel_noise_inflation);
  EXPECT_EQ(config.estimator.T_body_cam0.matrix(), defaults.estimator.T_body_cam0.matrix());
  const std::string warnings = log.text();
  for (const char* key : {"max_cnt", "td", "acc_n", "body_T_cam0"}) {
    EXPECT_TRUE(contains(warnings, std::string("'") + key + "'")) << key << "\n" << warnings;
  }
  EXPECT_TRUE(contains(warnings, path)) << warnings;
  EXPECT_FALSE(contains(warnings, "min_dist")) << warnings;
}

}  // namespace
}  // namespace walkvio::odometry
