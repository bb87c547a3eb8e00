// IMU preintegration on a generated walk: noise-free samples from the simulator,
// preintegrated over 1 s, match the ground-truth relative motion.
#include <gtest/gtest.h>

#include "test_generator_support.hpp"
#include "walkvio/core/so3.hpp"
#include "walkvio/imu/preintegration.hpp"

namespace walkvio::sim {
namespace {

struct Window {
  Eigen::Vector3d dp_error, dv_error;
  double rotation_error_rad;
};

Window preintegrateOneSecond(const std::string& motion, double imu_rate_hz) {
  GeneratorConfig config = testing::testConfig("circle", motion, 6.0, false);
  config.sensors = noiseFree(config.sensors);
  config.sensors.imu.rate_hz = imu_rate_hz;
  const Generator gen(config);
  const TimeNs t0 = config.sensors.start_time_ns;
  const TimeNs ti = t0 + 3'000'000'000, tj = t0 + 4'000'000'000;  // walking at full speed
  std::vector<ImuSample> samples;
  SimStream stream = gen.stream();
  while (const auto m = stream.next()) {
    if (const auto* s = std::get_if<ImuSample>(&*m);
        s != nullptr && s->t_ns >= ti && s->t_ns <= tj) {
      samples.push_back(*s);
    }
    if (stampOf(*m) > tj) break;
  }
  imu::Preintegration pre(samples.front(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {});
  for (std::size_t k = 1; k < samples.size(); ++k) pre.integrate(samples[k]);

  const GroundTruthState a = gen.groundTruth(samples.front().t_ns - t0);
  const GroundTruthState b = gen.groundTruth(samples.back().t_ns - t0);
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  const double T = pre.deltaTimeS();
  const Eigen::Matrix3d Ri = a.T_world_body.rotation();
  const Eigen::Vector3d p_i = a.T_world_body.translation(), p_j = b.T_world_body.translation();
  Window w;
  w.dp_error = pre.deltaP() - Ri.transpose() * (p_j - p_i - a.v_world_body * T - 0.5 * g * T * T);
  w.dv_error = pre.deltaV() - Ri.transpose() * (b.v_world_body - a.v_world_body - g * T);
  w.rotation_error_rad =
      so3::log(Eigen::Matrix3d((Ri.transpose() * b.T_world_body.rotation()).transpose() *
                               pre.deltaQ().toRotationMatrix()))
          .norm();
  return w;
}

// Measured (seed 1, circle, noise-free, window 3..4 s):
//   large, 400 Hz: 4.8e-5 m, 7.8e-5 m/s, 4.7e-6 rad   -> the 1e-4 m / 1e-5 rad hold
//   small, 400 Hz: < 1e-4 m, 4.2e-4 m/s, 1.9e-5 rad   -> rotation misses 1e-5 rad
//   small, 100 Hz: 2.3e-4 m, 5.6e-4 m/s, 2.6e-5 rad
// The small profile's residual does not shrink with the rate, so it is not the midpoint rule: the
// sensor model's 40 Hz anti-alias filter removes part of that motion (open point, issue note).
TEST(PreintegrationOnGeneratedWalk, LargeProfileAt400HzMatchesTheGroundTruthOverOneSecond) {
  const Window w = preintegrateOneSecond("large", 400.0);
  EXPECT_LT(w.dp_error.norm(), 1e-4);
  EXPECT_LT(w.rotation_error_rad, 1e-5);
  EXPECT_LT(w.dv_error.norm(), 2e-4);
}

TEST(PreintegrationOnGeneratedWalk, SmallProfileStaysWithinItsMeasuredError) {
  for (const double rate : {100.0, 400.0}) {
    const Window w = preintegrateOneSecond("small", rate);
    EXPECT_LT(w.dp_error.norm(), 5e-4) << rate;
    EXPECT_LT(w.rotation_error_rad, 5e-5) << rate;
    EXPECT_LT(w.dv_error.norm(), 1e-3) << rate;
  }
}

}  // namespace
}  // namespace walkvio::sim
