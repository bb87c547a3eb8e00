#include <gtest/gtest.h>

#include <fstream>

#include "../support/fixtures.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/estimator_config.hpp"

namespace walkvio::io {
namespace {

std::string writeConfig(const std::string& name, const std::string& text) {
  const auto path = testing::makeTempDir("cfg_" + name) / name;
  std::ofstream(path) << text;
  return path.string();
}

void expectConfigError(const std::string& path, const std::string& key) {
  estimator::EstimatorOptions o;
  vision::TrackerOptions t;
  try {
    loadEstimatorConfig(path, o, t);
    FAIL() << "no error for " << path;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(EstimatorConfig, ShippedFileHoldsTheDefaults) {
  estimator::EstimatorOptions o;
  vision::TrackerOptions t;
  loadEstimatorConfig(std::string(WALKVIO_SOURCE_DIR) + "/config/estimator.yaml", o, t);
  const estimator::EstimatorOptions d;
  const vision::TrackerOptions td;
  EXPECT_EQ(o.window_size, d.window_size);
  EXPECT_EQ(o.solver.max_num_iterations, d.solver.max_num_iterations);
  EXPECT_EQ(o.solver.max_solver_time_s, d.solver.max_solver_time_s);
  EXPECT_EQ(o.keyframe.min_parallax_px, d.keyframe.min_parallax_px);
  EXPECT_EQ(o.failure.max_position_jump_m, d.failure.max_position_jump_m);
  EXPECT_EQ(o.initial_accel_bias_sigma, d.initial_accel_bias_sigma);
  EXPECT_EQ(t.max_cnt, td.max_cnt);
  EXPECT_EQ(t.window_size, td.window_size);
  EXPECT_EQ(t.ransac, td.ransac);
}

TEST(EstimatorConfig, OnlyPresentKeysChangeTheOptions) {
  estimator::EstimatorOptions o;
  vision::TrackerOptions t;
  loadEstimatorConfig(writeConfig("partial.yaml",
                                  "estimator:\n  solver:\n    max_num_iterations: 20\n"
                                  "tracker:\n  max_cnt: 200\nimu:\n  gyro_noise_density: 0.01\n"),
                      o, t);
  EXPECT_EQ(o.solver.max_num_iterations, 20);
  EXPECT_EQ(t.max_cnt, 200);
  EXPECT_EQ(o.imu_noise.gyro_noise_density, 0.01);
  EXPECT_EQ(o.window_size, estimator::EstimatorOptions{}.window_size);
}

TEST(EstimatorConfig, UnknownAndIllTypedKeysNameTheKey) {
  expectConfigError(writeConfig("unknown.yaml", "estimator:\n  solver:\n    max_iters: 3\n"),
                    "estimator.solver.max_iters");
  expectConfigError(writeConfig("top.yaml", "estimater:\n  window_size: 3\n"), "estimater");
  expectConfigError(writeConfig("type.yaml", "estimator:\n  window_size: ten\n"),
                    "estimator.window_size");
  expectConfigError(writeConfig("range.yaml", "estimator:\n  window_size: 1\n"),
                    "estimator.window_size");
  expectConfigError(writeConfig("map.yaml", "tracker: 3\n"), "tracker");
}

TEST(EstimatorConfig, ReadsVinsFusionFiles) {
  const std::string path =
      writeConfig("vins.yaml",
                  "%YAML:1.0\n"
                  "imu: 1\nnum_of_cam: 2\nimu_topic: \"/imu0\"\n"
                  "output_path: \"/tmp/\"\ncam0_calib: \"cam0.yaml\"\n"
                  "max_cnt: 120\nmin_dist: 25\nF_threshold: 1.5\n"
                  "acc_n: 0.08\ngyr_n: 0.004\nacc_w: 0.00004\ngyr_w: 2.0e-6\n"
                  "g_norm: 9.805\nestimate_td: 1\ntd: 0.002\n"
                  "max_solver_time: 0.05\nmax_num_iterations: 10\n"
                  "keyframe_parallax: 12.0\n"
                  "body_T_cam0: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n"
                  "   data: [0, 0, 1, 0.1, -1, 0, 0, 0.02, 0, -1, 0, 0.03, 0, 0, 0, 1]\n");
  estimator::EstimatorOptions o;
  vision::TrackerOptions t;
  const ConfigOverrides overrides = loadEstimatorConfig(path, o, t);
  EXPECT_EQ(t.max_cnt, 120);
  EXPECT_EQ(t.min_dist, 25);
  EXPECT_EQ(t.F_threshold, 1.5);
  EXPECT_EQ(o.imu_noise.accel_noise_density, 0.08);
  EXPECT_EQ(o.gravity_m_s2, 9.805);
  EXPECT_TRUE(o.estimate_td);
  EXPECT_EQ(o.td_s, 0.002);
  EXPECT_EQ(o.solver.max_num_iterations, 10);
  EXPECT_EQ(o.keyframe.min_parallax_px, 12.0);
  EXPECT_TRUE(overrides.T_body_cam0);
  EXPECT_FALSE(overrides.T_body_cam1);
  EXPECT_NEAR((o.T_body_cam0.translation() - Eigen::Vector3d(0.1, 0.02, 0.03)).norm(), 0.0, 1e-15);
  expectConfigError(writeConfig("vins_bad.yaml", "%YAML:1.0\nmax_cnt: 120\nfoo_bar: 3\n"),
                    "foo_bar");
  expectConfigError(writeConfig("vins_type.yaml", "%YAML:1.0\nmax_cnt: \"many\"\n"), "max_cnt");
}

}  // namespace
}  // namespace walkvio::io
