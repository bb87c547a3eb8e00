// config/estimator.yaml documents every key of the Config with its default: loading it must give
// a default-constructed Config, field by field (the defaults are written once, in the option
// structs; the file repeats them for the reader and this test keeps the two equal).

#include <gtest/gtest.h>

#include <string>

#include "walkvio/odometry/config_loader.hpp"
#include "walkvio/odometry/mode.hpp"

namespace walkvio::odometry {
namespace {

#define WALKVIO_EXPECT_SAME(field) EXPECT_EQ(loaded.field, defaults.field) << #field

TEST(ConfigDefaults, ShippedFileEqualsADefaultConstructedConfig) {
  const Config loaded = loadConfig(std::string(WALKVIO_SOURCE_DIR) + "/config/estimator.yaml");
  const Config defaults;
  // estimator
  WALKVIO_EXPECT_SAME(estimator.window_size);
  WALKVIO_EXPECT_SAME(estimator.gravity_m_s2);
  WALKVIO_EXPECT_SAME(estimator.accel_noise_inflation);
  WALKVIO_EXPECT_SAME(estimator.gyro_noise_inflation);
  EXPECT_EQ(loaded.estimator.T_body_cam0.matrix(), defaults.estimator.T_body_cam0.matrix());
  EXPECT_EQ(loaded.estimator.T_body_cam1.matrix(), defaults.estimator.T_body_cam1.matrix());
  WALKVIO_EXPECT_SAME(estimator.focal_length_px);
  WALKVIO_EXPECT_SAME(estimator.use_imu);
  WALKVIO_EXPECT_SAME(estimator.use_vision);
  WALKVIO_EXPECT_SAME(estimator.estimate_extrinsics);
  WALKVIO_EXPECT_SAME(estimator.estimate_td);
  WALKVIO_EXPECT_SAME(estimator.td_s);
  WALKVIO_EXPECT_SAME(estimator.max_td_change_s);
  WALKVIO_EXPECT_SAME(estimator.min_observations);
  WALKVIO_EXPECT_SAME(estimator.outlier_reprojection_px);
  WALKVIO_EXPECT_SAME(estimator.max_depth_m);
  WALKVIO_EXPECT_SAME(estimator.initial_accel_bias_sigma);
  WALKVIO_EXPECT_SAME(estimator.initial_gyro_bias_sigma);
  WALKVIO_EXPECT_SAME(estimator.repropagate_accel_bias);
  WALKVIO_EXPECT_SAME(estimator.repropagate_gyro_bias);
  // imu
  WALKVIO_EXPECT_SAME(estimator.imu_noise.accel_noise_density);
  WALKVIO_EXPECT_SAME(estimator.imu_noise.gyro_noise_density);
  WALKVIO_EXPECT_SAME(estimator.imu_noise.accel_random_walk);
  WALKVIO_EXPECT_SAME(estimator.imu_noise.gyro_random_walk);
  WALKVIO_EXPECT_SAME(estimator.imu_noise.max_sample_gap_s);
  WALKVIO_EXPECT_SAME(estimator.imu_noise.gap_accel_sigma);
  WALKVIO_EXPECT_SAME(estimator.imu_noise.gap_gyro_sigma);
  // estimator.solver
  WALKVIO_EXPECT_SAME(estimator.solver.max_num_iterations);
  WALKVIO_EXPECT_SAME(estimator.solver.max_solver_time_s);
  WALKVIO_EXPECT_SAME(estimator.solver.function_tolerance);
  WALKVIO_EXPECT_SAME(estimator.solver.reprojection_huber_px);
  WALKVIO_EXPECT_SAME(estimator.solver.reprojection_sigma_px);
  WALKVIO_EXPECT_SAME(estimator.solver.backend);
  // estimator.keyframe
  WALKVIO_EXPECT_SAME(estimator.keyframe.min_parallax_px);
  WALKVIO_EXPECT_SAME(estimator.keyframe.min_tracked);
  WALKVIO_EXPECT_SAME(estimator.keyframe.min_long_tracks);
  // estimator.failure
  WALKVIO_EXPECT_SAME(estimator.failure.enabled);
  WALKVIO_EXPECT_SAME(estimator.failure.max_accel_bias);
  WALKVIO_EXPECT_SAME(estimator.failure.max_gyro_bias);
  WALKVIO_EXPECT_SAME(estimator.failure.max_position_jump_m);
  WALKVIO_EXPECT_SAME(estimator.failure.max_speed_m_s);
  WALKVIO_EXPECT_SAME(estimator.failure.max_rotation_jump_deg);
  WALKVIO_EXPECT_SAME(estimator.failure.min_tracked_features);
  WALKVIO_EXPECT_SAME(estimator.failure.lost_frames);
  WALKVIO_EXPECT_SAME(estimator.failure.leg_fallback);
  WALKVIO_EXPECT_SAME(estimator.failure.restart_lookback_s);
  WALKVIO_EXPECT_SAME(estimator.failure.max_init_accel_deviation);
  // legs
  WALKVIO_EXPECT_SAME(estimator.legs.enabled);
  WALKVIO_EXPECT_SAME(estimator.legs.adaptive);
  WALKVIO_EXPECT_SAME(estimator.legs.weight);
  WALKVIO_EXPECT_SAME(estimator.legs.leg_inertial_weight);
  WALKVIO_EXPECT_SAME(estimator.legs.encoder_noise_rad);
  WALKVIO_EXPECT_SAME(estimator.legs.foot_sigma_m);
  WALKVIO_EXPECT_SAME(estimator.legs.slip_sigma_m_s);
  WALKVIO_EXPECT_SAME(estimator.legs.loss);
  WALKVIO_EXPECT_SAME(estimator.legs.loss_scale);
  WALKVIO_EXPECT_SAME(estimator.legs.gate);
  WALKVIO_EXPECT_SAME(estimator.legs.gate_chi2);
  WALKVIO_EXPECT_SAME(estimator.legs.max_sample_gap_s);
  WALKVIO_EXPECT_SAME(estimator.legs.joint_smoothing_s);
  WALKVIO_EXPECT_SAME(estimator.legs.wait_for_data_s);
  WALKVIO_EXPECT_SAME(estimator.legs.frame_rate_hz);
  WALKVIO_EXPECT_SAME(estimator.legs.adaptive_weight.form);
  WALKVIO_EXPECT_SAME(estimator.legs.adaptive_weight.lambda_ref_px2);
  WALKVIO_EXPECT_SAME(estimator.legs.adaptive_weight.gamma_min);
  WALKVIO_EXPECT_SAME(estimator.legs.adaptive_weight.gamma_max);
  WALKVIO_EXPECT_SAME(estimator.legs.adaptive_weight.min_frames);
  // legs.contact
  WALKVIO_EXPECT_SAME(contact.source);
  WALKVIO_EXPECT_SAME(contact.force_on_N);
  WALKVIO_EXPECT_SAME(contact.force_off_N);
  WALKVIO_EXPECT_SAME(contact.min_hold_s);
  WALKVIO_EXPECT_SAME(contact.force_mid_N);
  WALKVIO_EXPECT_SAME(contact.force_scale_N);
  WALKVIO_EXPECT_SAME(contact.probability_threshold);
  WALKVIO_EXPECT_SAME(contact.probability_band);
  WALKVIO_EXPECT_SAME(contact.kinematic_weight);
  WALKVIO_EXPECT_SAME(contact.kinematic_sigma_m_s);
  // tracker
  WALKVIO_EXPECT_SAME(tracker.max_cnt);
  WALKVIO_EXPECT_SAME(tracker.min_dist);
  WALKVIO_EXPECT_SAME(tracker.quality_level);
  WALKVIO_EXPECT_SAME(tracker.block_size);
  WALKVIO_EXPECT_SAME(tracker.pyramid_levels);
  WALKVIO_EXPECT_SAME(tracker.window_size);
  WALKVIO_EXPECT_SAME(tracker.klt_max_iterations);
  WALKVIO_EXPECT_SAME(tracker.klt_epsilon);
  WALKVIO_EXPECT_SAME(tracker.flow_back);
  WALKVIO_EXPECT_SAME(tracker.flow_back_threshold);
  WALKVIO_EXPECT_SAME(tracker.flow_back_pyramid_levels);
  WALKVIO_EXPECT_SAME(tracker.border_px);
  WALKVIO_EXPECT_SAME(tracker.predicted_levels);
  WALKVIO_EXPECT_SAME(tracker.ransac);
  WALKVIO_EXPECT_SAME(tracker.F_threshold);
  WALKVIO_EXPECT_SAME(tracker.ransac_confidence);
  WALKVIO_EXPECT_SAME(tracker.equalize);
  WALKVIO_EXPECT_SAME(tracker.clahe_clip_limit);
  WALKVIO_EXPECT_SAME(tracker.clahe_tile_grid);
  WALKVIO_EXPECT_SAME(tracker.stereo_track);
  WALKVIO_EXPECT_SAME(tracker.stereo_predicted_levels);
  WALKVIO_EXPECT_SAME(tracker.stereo_min_disparity_px);
  WALKVIO_EXPECT_SAME(tracker.stereo_max_vertical_px);
  WALKVIO_EXPECT_SAME(tracker.detect_frozen);
  WALKVIO_EXPECT_SAME(tracker.max_track_gap_s);
  // pipeline
  WALKVIO_EXPECT_SAME(pipeline.threaded);
  WALKVIO_EXPECT_SAME(pipeline.queue_capacity);
}

#undef WALKVIO_EXPECT_SAME

TEST(ConfigDefaults, ModesArePresetsOfTheLegAndVisionSwitches) {
  struct Expected {
    RunMode mode;
    bool legs, adaptive, vision;
  };
  for (const Expected& e : {Expected{RunMode::kVio, false, false, true},
                            Expected{RunMode::kVioLeg, true, false, true},
                            Expected{RunMode::kWalkVio, true, true, true},
                            Expected{RunMode::kLegInertial, true, false, false}}) {
    Config config;
    config.estimator.legs.weight = 7.0;  // anything else is left as it is
    applyMode(e.mode, config);
    EXPECT_EQ(config.estimator.legs.enabled, e.legs) << toString(e.mode);
    EXPECT_EQ(config.estimator.legs.adaptive, e.adaptive) << toString(e.mode);
    EXPECT_EQ(config.estimator.use_vision, e.vision) << toString(e.mode);
    EXPECT_EQ(config.estimator.legs.weight, 7.0) << toString(e.mode);
    EXPECT_EQ(runModeFromString(toString(e.mode)), e.mode);
  }
}

}  // namespace
}  // namespace walkvio::odometry
