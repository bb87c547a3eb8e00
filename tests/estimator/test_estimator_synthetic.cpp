// The estimator end to end on synthetic feature tracks and closed-form IMU data: it initializes,
// tracks with an accuracy bound, and survives bad input: a NaN sample, an out-of-order sample, a
// 0.3 s IMU gap and a missing image.
#include <gtest/gtest.h>

#include "synthetic_features.hpp"
#include "walkvio/estimator/estimator.hpp"
#include "walkvio/eval/evaluate.hpp"

namespace walkvio::estimator {
namespace {

constexpr TimeNs kMs = 1'000'000;

struct RunResult {
  std::vector<StampedPose> estimate;
  std::vector<StampedPose> truth;
  int resets = 0;
  TimeNs first_output_ns = -1;
  int imu_rate_outputs = 0;
};

// Pixel noise 0.1 px: the front end's median tracking error on rendered images is 0.07 px
// (docs/frontend.md). The solver gets a generous time budget so the iteration count, not the
// machine's load, decides the result (the test must be deterministic).
RunResult run(double seconds, bool bad_input, testing::Scenario scenario = {},
              double pixel_sigma = 0.1, bool blind_second = false) {
  EstimatorOptions options;
  options.solver.max_solver_time_s = 10.0;
  testing::SyntheticStereo rig(7);
  testing::SyntheticTracker tracker(rig, pixel_sigma, 11);
  options.T_body_cam0 = rig.T_body_cam0;
  options.T_body_cam1 = rig.T_body_cam1;
  Estimator estimator(options);
  RunResult out;
  estimator.setFrameCallback([&](const FrameResult& r) {
    if (r.status == EstimatorStatus::kReset) ++out.resets;
    if (!r.state) return;
    if (out.first_output_ns < 0) out.first_output_ns = r.t_ns;
    out.estimate.push_back({r.t_ns, r.state->T_world_body});
    const double t = nsToSeconds(r.t_ns);
    out.truth.push_back({r.t_ns, Se3(Eigen::Quaterniond(scenario.R(t)), scenario.p(t))});
  });
  estimator.setImuRateCallback([&](const EstimatorState&) { ++out.imu_rate_outputs; });
  const TimeNs end = static_cast<TimeNs>(seconds * 1e9);
  TimeNs next_frame = 50 * kMs;
  for (TimeNs t = 0; t <= end; t += 5 * kMs) {
    ImuSample sample = scenario.imu(t);
    if (bad_input && t == 6000 * kMs) sample.accel_m_s2.x() = std::nan("");
    if (bad_input && t == 7000 * kMs) sample.t_ns -= 20 * kMs;          // out of order
    const bool in_gap = bad_input && t > 8000 * kMs && t < 8300 * kMs;  // 0.3 s without IMU
    if (!in_gap) estimator.addImu(sample);
    if (t >= next_frame) {
      vision::FrameFeatures frame = tracker.frame(scenario, next_frame);
      // A blind second (lens covered): frames arrive but without features.
      if (blind_second && next_frame > 8000 * kMs && next_frame <= 9000 * kMs)
        frame.features.clear();
      if (bad_input && next_frame == 10000 * kMs) frame.status = vision::FrameStatus::kEmptyImage;
      estimator.addFrame(frame);
      next_frame += 50 * kMs;
    }
  }
  estimator.flush();
  out.resets = estimator.resetCount();
  return out;
}

TEST(EstimatorSynthetic, InitializesQuicklyAndTracksToCentimetres) {
  const RunResult r = run(20.0, false);
  ASSERT_GT(r.estimate.size(), 300U);
  EXPECT_EQ(r.resets, 0);
  EXPECT_LT(r.first_output_ns, 2000 * kMs);  // initialized within 2 s
  EXPECT_GT(r.imu_rate_outputs, 3000);
  const eval::EvalResult e = eval::evaluate(r.truth, r.estimate);
  std::cout << "synthetic 20 s: ATE rmse " << e.ate_trans_m.rmse << " m, max " << e.ate_trans_m.max
            << " m over " << e.gt_length_m << " m\n";
  EXPECT_LT(e.ate_trans_m.rmse, 0.03);
  EXPECT_LT(e.ate_rot_deg.rmse, 0.5);
}

TEST(EstimatorSynthetic, SurvivesNanAndOutOfOrderSamplesAnImuGapAndAMissingImage) {
  const RunResult r = run(15.0, true);
  ASSERT_GT(r.estimate.size(), 200U);
  const eval::EvalResult e = eval::evaluate(r.truth, r.estimate);
  std::cout << "synthetic with bad input: ATE rmse " << e.ate_trans_m.rmse << " m, resets "
            << r.resets << "\n";
  EXPECT_EQ(r.resets, 0);
  EXPECT_LT(e.ate_trans_m.rmse, 0.02);  // measured 0.005 m, as without the bad input
}

TEST(EstimatorSynthetic, DetectsLostVisionResetsAndReinitializes) {
  const RunResult r = run(15.0, false, {}, 0.1, true);
  EXPECT_GE(r.resets, 1);  // "vision lost" after lost_frames frames without features
  // Poses continue after the reset: frames from 9 s on are estimated again.
  ASSERT_FALSE(r.estimate.empty());
  EXPECT_GT(r.estimate.back().t_ns, 14000 * kMs);
  int after = 0;
  for (const auto& p : r.estimate) after += p.t_ns > 9500 * kMs ? 1 : 0;
  EXPECT_GT(after, 90);  // of 110 frames in 9.5..15 s
  // Re-initialized from the last good pose, so the trajectory stays consistent.
  const eval::EvalResult e = eval::evaluate(r.truth, r.estimate);
  std::cout << "with a blind second: ATE rmse " << e.ate_trans_m.rmse << " m, resets " << r.resets
            << "\n";
  EXPECT_LT(e.ate_trans_m.rmse, 0.2);
}

}  // namespace
}  // namespace walkvio::estimator
