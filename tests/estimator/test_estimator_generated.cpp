// End to end on a generated walk (issue 6): the simulator's stereo images and IMU, streamed in
// memory through the front end into the estimator, give centimetre accuracy; the same bound
// catches a broken estimator (the IMU factors switched off); bad input mid-sequence (a NaN sample,
// a 0.3 s IMU gap, a missing image) is reported and survived.
#include <gtest/gtest.h>

#include "walkvio/estimator/vio_pipeline.hpp"
#include "walkvio/eval/evaluate.hpp"
#include "walkvio/io/motion_profile_yaml.hpp"
#include "walkvio/io/robot_config_yaml.hpp"
#include "walkvio/sim/generator.hpp"

namespace walkvio::estimator {
namespace {

struct GeneratedRun {
  std::vector<StampedPose> estimate, truth;
  int resets = 0;
  TimeNs first_state_after_start_ns = -1;
};

GeneratedRun runGenerated(bool use_imu, bool bad_input = false) {
  const std::string src = WALKVIO_SOURCE_DIR;
  sim::GeneratorConfig config;
  config.seed = 3;  // not a benchmark seed
  config.duration_s = 10.0;
  config.path.shape = sim::PathShape::kCircle;
  config.motion = io::loadMotionProfile(src + "/config/sim/motion_small.yaml");
  config.robot = io::loadRobotConfig(src + "/config/robots/anymal_c.yaml");
  const sim::Generator gen(config);

  EstimatorOptions options;
  options.use_imu = use_imu;
  options.T_body_cam0 = gen.cameraRig().T_body_cam(0);
  options.T_body_cam1 = gen.cameraRig().T_body_cam(1);
  options.solver.max_solver_time_s = 10.0;  // iteration-bound, so the result is deterministic
  const sim::PinholeCamera pinhole;
  options.focal_length_px = pinhole.fx;
  const vision::CameraModel camera(vision::pinholeIntrinsics(
      pinhole.width, pinhole.height, pinhole.fx, pinhole.fy, pinhole.cx, pinhole.cy));
  VioPipeline pipeline(options, vision::TrackerOptions{}, camera, camera);

  GeneratedRun run;
  const TimeNs t0 = config.sensors.start_time_ns;
  pipeline.setFrameCallback([&](const PipelineFrame& f) {
    if (f.result.status == EstimatorStatus::kReset) ++run.resets;
    if (!f.result.state) return;
    if (run.first_state_after_start_ns < 0) run.first_state_after_start_ns = f.result.t_ns - t0;
    run.estimate.push_back({f.result.t_ns, f.result.state->T_world_body});
    run.truth.push_back({f.result.t_ns, gen.groundTruth(f.result.t_ns - t0).T_world_body});
  });
  sim::SimStream stream = gen.stream();
  while (auto m = stream.next()) {
    const TimeNs t = sim::stampOf(*m) - t0;
    if (const auto* imu = std::get_if<ImuSample>(&*m)) {
      ImuSample sample = *imu;
      if (bad_input && t == 5'000'000'000) sample.gyro_rad_s.y() = std::nan("");
      const bool in_gap = bad_input && t > 6'000'000'000 && t < 6'300'000'000;  // 0.3 s
      if (!in_gap) pipeline.addImu(sample);
    }
    if (const auto* frame = std::get_if<sim::StereoFrame>(&*m)) {
      const bool missing = bad_input && t == 7'000'000'000;  // a lost image
      pipeline.addStereo(frame->t_ns, missing ? cv::Mat() : frame->left, frame->right);
    }
  }
  pipeline.flush();
  return run;
}

TEST(EstimatorOnGeneratedWalk, TracksACircleToCentimetresAndCatchesABrokenEstimator) {
  const GeneratedRun vio = runGenerated(true);
  ASSERT_GT(vio.estimate.size(), 150U);
  EXPECT_EQ(vio.resets, 0);
  EXPECT_LT(vio.first_state_after_start_ns, 2'000'000'000);  // initialized within 2 s
  const eval::EvalResult e = eval::evaluate(vio.truth, vio.estimate);
  std::cout << "vio: ATE rmse " << e.ate_trans_m.rmse << " m over " << e.gt_length_m << " m\n";
  // [m] measured 0.0027 m with IMU, 0.0124 m without (stereo only), on 10 s of this walk.
  constexpr double kBound = 0.008;
  EXPECT_LT(e.ate_trans_m.rmse, kBound);

  const GeneratedRun broken = runGenerated(false);
  const eval::EvalResult b = eval::evaluate(broken.truth, broken.estimate);
  std::cout << "without IMU factors: ATE rmse " << b.ate_trans_m.rmse << " m\n";
  EXPECT_GT(b.ate_trans_m.rmse, kBound);
}

TEST(EstimatorOnGeneratedWalk, SurvivesANanSampleAnImuGapAndAMissingImage) {
  const GeneratedRun run = runGenerated(true, true);
  ASSERT_GT(run.estimate.size(), 150U);
  EXPECT_EQ(run.resets, 0);
  const eval::EvalResult e = eval::evaluate(run.truth, run.estimate);
  std::cout << "vio with bad input: ATE rmse " << e.ate_trans_m.rmse << " m\n";
  EXPECT_LT(e.ate_trans_m.rmse, 0.008);  // the clean run's bound
}

}  // namespace
}  // namespace walkvio::estimator
