#include <gtest/gtest.h>

#include <fstream>

#include "../support/fixtures.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/odometry/config_loader.hpp"

namespace walkvio::odometry {
namespace {

std::string writeConfig(const std::string& name, const std::string& text) {
  const auto path = testing::makeTempDir("cfg_" + name) / name;
  std::ofstream(path) << text;
  return path.string();
}

void expectConfigError(const std::string& path, const std::string& key) {
  try {
    loadConfig(path);
    FAIL() << "no error for " << path;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(ConfigLoader, ReadsTheLegSection) {
  const Config config = loadConfig(writeConfig("legs.yaml",
                                  "legs:\n  weight: 2.5\n  leg_inertial_weight: 1.5\n"
                                  "  loss: huber\n  gate: false\n"
                                  "  adaptive:\n    gamma_form: principal\n    gamma_min: 2\n    gamma_max: 3\n"
                                  "  contact:\n    source: force\n    force_on_N: 30\n"));
  const estimator::EstimatorOptions& o = config.estimator;
  const legs::ContactOptions& c = config.contact;
  EXPECT_EQ(o.legs.weight, 2.5);
  EXPECT_EQ(o.legs.leg_inertial_weight, 1.5);
  EXPECT_EQ(o.legs.loss, estimator::RobustLoss::kHuber);
  EXPECT_FALSE(o.legs.gate);
  EXPECT_EQ(o.legs.adaptive_weight.form, estimator::GammaForm::kPrincipal);
  EXPECT_EQ(o.legs.adaptive_weight.gamma_min, 2.0);
  EXPECT_EQ(o.legs.adaptive_weight.gamma_max, 3.0);
  EXPECT_EQ(c.source, legs::ContactSource::kForce);
  EXPECT_EQ(c.force_on_N, 30.0);
  expectConfigError(writeConfig("loss.yaml", "legs:\n  loss: l2\n"), "legs.loss");
  expectConfigError(writeConfig("smooth.yaml", "legs:\n  joint_smoothing_s: 0.5\n"),
                    "legs.joint_smoothing_s");
  expectConfigError(writeConfig("smooth_neg.yaml", "legs:\n  joint_smoothing_s: -0.01\n"),
                    "legs.joint_smoothing_s");
  expectConfigError(writeConfig("form.yaml", "legs:\n  adaptive:\n    gamma_form: eig\n"),
                    "legs.adaptive.gamma_form");
  expectConfigError(writeConfig("src.yaml", "legs:\n  contact:\n    source: guess\n"),
                    "legs.contact.source");
  expectConfigError(writeConfig("clamp.yaml", "legs:\n  adaptive:\n    gamma_min: 0\n"),
                    "legs.adaptive.gamma_min");
  expectConfigError(writeConfig("weight0.yaml", "legs:\n  weight: 0\n"), "legs.weight");
  expectConfigError(writeConfig("weight_nan.yaml", "legs:\n  weight: .nan\n"), "legs.weight");
  expectConfigError(writeConfig("li_weight.yaml", "legs:\n  leg_inertial_weight: -1\n"),
                    "legs.leg_inertial_weight");
  expectConfigError(writeConfig("legkey.yaml", "legs:\n  wieght: 2\n"), "legs.wieght");
}

TEST(ConfigLoader, SolverBackend) {
  EXPECT_EQ(Config{}.estimator.solver.backend, estimator::WindowSolverBackend::kOwn);
  const Config config = loadConfig(writeConfig("backend.yaml", "estimator:\n  solver:\n    backend: ceres\n"));
  const estimator::EstimatorOptions& o = config.estimator;
  EXPECT_EQ(o.solver.backend, estimator::WindowSolverBackend::kCeres);
  expectConfigError(writeConfig("backend_bad.yaml", "estimator:\n  solver:\n    backend: g2o\n"),
                    "estimator.solver.backend");
}

TEST(ConfigLoader, OnlyPresentKeysChangeTheOptions) {
  const Config config = loadConfig(writeConfig("partial.yaml",
                                  "estimator:\n  solver:\n    max_num_iterations: 20\n"
                                  "tracker:\n  max_cnt: 200\nimu:\n  gyro_noise_density: 0.01\n"));
  const estimator::EstimatorOptions& o = config.estimator;
  const vision::TrackerOptions& t = config.tracker;
  EXPECT_EQ(o.solver.max_num_iterations, 20);
  EXPECT_EQ(t.max_cnt, 200);
  EXPECT_EQ(o.imu_noise.gyro_noise_density, 0.01);
  EXPECT_EQ(o.window_size, estimator::EstimatorOptions{}.window_size);
}

TEST(ConfigLoader, UnknownAndIllTypedKeysNameTheKey) {
  expectConfigError(writeConfig("unknown.yaml", "estimator:\n  solver:\n    max_iters: 3\n"),
                    "estimator.solver.max_iters");
  expectConfigError(writeConfig("top.yaml", "estimater:\n  window_size: 3\n"), "estimater");
  expectConfigError(writeConfig("type.yaml", "estimator:\n  window_size: ten\n"),
                    "estimator.window_size");
  expectConfigError(writeConfig("range.yaml", "estimator:\n  window_size: 1\n"),
                    "estimator.window_size");
  expectConfigError(writeConfig("map.yaml", "tracker: 3\n"), "tracker");
  expectConfigError(writeConfig("infl.yaml", "imu:\n  accel_noise_inflation: 0\n"),
                    "imu.accel_noise_inflation");
  expectConfigError(writeConfig("infl_nan.yaml", "imu:\n  gyro_noise_inflation: .nan\n"),
                    "imu.gyro_noise_inflation");
  expectConfigError(writeConfig("lookback.yaml", "estimator:\n  failure:\n    restart_lookback_s: -1\n"),
                    "estimator.failure.restart_lookback_s");
  expectConfigError(writeConfig("gap.yaml", "tracker:\n  max_track_gap_s: 0\n"),
                    "tracker.max_track_gap_s");
}

TEST(ConfigLoader, ReadsTheRecoveryKeys) {
  const Config config = loadConfig(writeConfig("recovery.yaml",
                                  "estimator:\n  failure:\n    leg_fallback: false\n"
                                  "    max_speed_m_s: 2.5\n    restart_lookback_s: 0.5\n"
                                  "    max_init_accel_deviation: 1.5\n"
                                  "tracker:\n  detect_frozen: false\n  max_track_gap_s: 0.2\n"));
  const estimator::EstimatorOptions& o = config.estimator;
  const vision::TrackerOptions& t = config.tracker;
  EXPECT_FALSE(o.failure.leg_fallback);
  EXPECT_EQ(o.failure.max_speed_m_s, 2.5);
  EXPECT_EQ(o.failure.restart_lookback_s, 0.5);
  EXPECT_EQ(o.failure.max_init_accel_deviation, 1.5);
  EXPECT_FALSE(t.detect_frozen);
  EXPECT_EQ(t.max_track_gap_s, 0.2);
}

TEST(ConfigLoader, ReadsTheImuNoiseInflationAndTheTdBound) {
  const Config config = loadConfig(writeConfig("imu_infl.yaml",
                                  "estimator:\n  max_td_change_s: 0.01\n"
                                  "imu:\n  accel_noise_inflation: 4.0\n  gyro_noise_inflation: 2.0\n"));
  const estimator::EstimatorOptions& o = config.estimator;
  EXPECT_EQ(o.accel_noise_inflation, 4.0);
  EXPECT_EQ(o.gyro_noise_inflation, 2.0);
  EXPECT_EQ(o.max_td_change_s, 0.01);
}

TEST(ConfigLoader, ReadsVinsFusionFiles) {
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
  const Config config = loadConfig(path);
  const estimator::EstimatorOptions& o = config.estimator;
  const vision::TrackerOptions& t = config.tracker;
  EXPECT_EQ(t.max_cnt, 120);
  EXPECT_EQ(t.min_dist, 25);
  EXPECT_EQ(t.F_threshold, 1.5);
  EXPECT_EQ(o.imu_noise.accel_noise_density, 0.08);
  // VINS-Fusion's densities are already inflated: ours is switched off.
  EXPECT_EQ(o.accel_noise_inflation, 1.0);
  EXPECT_EQ(o.gyro_noise_inflation, 1.0);
  EXPECT_EQ(o.gravity_m_s2, 9.805);
  EXPECT_TRUE(o.estimate_td);
  EXPECT_EQ(o.td_s, 0.002);
  EXPECT_EQ(o.solver.max_num_iterations, 10);
  EXPECT_EQ(o.keyframe.min_parallax_px, 12.0);
  EXPECT_EQ(o.T_body_cam1.matrix(), Config{}.estimator.T_body_cam1.matrix());
  EXPECT_NEAR((o.T_body_cam0.translation() - Eigen::Vector3d(0.1, 0.02, 0.03)).norm(), 0.0, 1e-15);
  expectConfigError(writeConfig("vins_bad.yaml", "%YAML:1.0\nmax_cnt: 120\nfoo_bar: 3\n"),
                    "foo_bar");
  expectConfigError(writeConfig("vins_type.yaml", "%YAML:1.0\nmax_cnt: \"many\"\n"), "max_cnt");
  // Found by fuzzing: a matrix without data made OpenCV throw cv::Exception out of the reader.
  expectConfigError(writeConfig("vins_nodata.yaml",
                                "%YAML:1.0\nbody_T_cam0: !!opencv-matrix\n   rows: 4\n   cols: 4\n"
                                "   dt: d\n"),
                    "body_T_cam0");
  expectConfigError(writeConfig("vins_scaled.yaml",
                                "%YAML:1.0\nbody_T_cam1: !!opencv-matrix\n   rows: 4\n   cols: 4\n"
                                "   dt: d\n   data: [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n"),
                    "body_T_cam1");
  expectConfigError(writeConfig("vins_nan.yaml", "%YAML:1.0\ntd: .nan\n"), "td");
  // Found by fuzzing: a count beyond int's range was cast to int (undefined behaviour).
  expectConfigError(writeConfig("vins_huge.yaml", "%YAML:1.0\nmin_dist: 1e300\n"), "min_dist");
  expectConfigError(writeConfig("vins_fraction.yaml", "%YAML:1.0\nmax_cnt: 150.5\n"), "max_cnt");
  expectConfigError(writeConfig("vins_iters.yaml", "%YAML:1.0\nmax_num_iterations: -3e9\n"),
                    "max_num_iterations");
  // Found by fuzzing: OpenCV threw cv::Exception while the root (a sequence) was walked.
  const std::string seq = writeConfig(
      "vins_seq.yaml", std::string("%YAML:1.0t\xf2\xff\xff\xff\n-   a: [1, 0, 0, 0.1, 0, 1, 0, 0, 0, 0, 1, "
                                   "0, 0, 0, 0, 1]\n"));
  EXPECT_THROW(loadConfig(seq), ParseError);
  // Found by fuzzing: OpenCV 4.6's reader looped forever on this block sequence. yaml-cpp reads
  // the map {a: 1}, whose key is then unknown.
  expectConfigError(writeConfig("vins_hang.yaml", "%YAML:1.0\n  a: 1\n-   -\n"), "a");
  // Found by fuzzing: OpenCV 4.6's reader looped forever on a malformed directive.
  EXPECT_THROW(loadConfig(writeConfig("vins_directive.yaml", "%YAML:1.nullrue\n  a: 1\n")),
               ParseError);
}

}  // namespace
}  // namespace walkvio::odometry
