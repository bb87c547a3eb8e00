// Sensor models of the generator on synthetic body motions: IMU filter, noise statistics, biases,
// touchdown vibration, encoder noise, camera mount and pixel noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/math.hpp"
#include "walkvio/core/so3.hpp"
#include "walkvio/sim/camera_rig.hpp"
#include "walkvio/sim/encoder_model.hpp"
#include "walkvio/sim/imu_model.hpp"
#include "walkvio/sim/render.hpp"
#include "walkvio/sim/sensor_config.hpp"
#include "walkvio/sim/world.hpp"

namespace walkvio::sim {
namespace {

constexpr TimeNs kSecond = 1'000'000'000;

ImuKinematicsFn staticBody(const Eigen::Matrix3d& R_world_body) {
  return [R_world_body](TimeNs) {
    ImuKinematics k;
    k.R_world_body = R_world_body;
    return k;
  };
}

std::vector<ImuSample> collect(const ImuModel& model, const ImuKinematicsFn& fn) {
  ImuSampler sampler(model, fn);
  std::vector<ImuSample> out;
  while (auto s = sampler.next()) out.push_back(*s);
  return out;
}

struct Stats {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d std = Eigen::Vector3d::Zero();
};

template <typename Get>
Stats stats(const std::vector<ImuSample>& samples, Get get) {
  Stats s;
  for (const ImuSample& x : samples) s.mean += get(x);
  s.mean /= static_cast<double>(samples.size());
  for (const ImuSample& x : samples) s.std += (get(x) - s.mean).cwiseAbs2();
  s.std = (s.std / static_cast<double>(samples.size() - 1)).cwiseSqrt();
  return s;
}

TEST(ImuModel, AtRestReadsGravityAlongBodyUp) {
  ImuConfig c = noiseFree(SensorConfig{}).imu;
  const ImuModel model(c, 2 * kSecond, {}, 1);
  // Level body: +g along body z (up).
  for (const ImuSample& s : collect(model, staticBody(Eigen::Matrix3d::Identity()))) {
    EXPECT_NEAR(s.accel_m_s2.z(), 9.81, 1e-12);
    EXPECT_NEAR(s.accel_m_s2.head<2>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(s.gyro_rad_s.norm(), 0.0, 1e-15);
  }
  // Tilted body: the specific force is R^T (0, 0, g), i.e. along the body's image of world up.
  const Eigen::Matrix3d R = so3::exp(Eigen::Vector3d(0.3, -0.2, 1.0));
  for (const ImuSample& s : collect(model, staticBody(R))) {
    EXPECT_NEAR((s.accel_m_s2 - R.transpose() * Eigen::Vector3d(0, 0, 9.81)).norm(), 0.0, 1e-12);
  }
}

TEST(ImuModel, StampsAndCounts) {
  ImuConfig c;
  c.rate_hz = 200.0;
  const ImuModel model(c, 3 * kSecond, {}, 1);
  EXPECT_EQ(model.periodNs(), 5'000'000);
  EXPECT_EQ(model.decimation(), 5);
  EXPECT_EQ(model.numSamples(), 601u);
  const std::vector<ImuSample> s = collect(model, staticBody(Eigen::Matrix3d::Identity()));
  ASSERT_EQ(s.size(), 601u);
  EXPECT_EQ(s.front().t_ns, 0);
  EXPECT_EQ(s.back().t_ns, 3 * kSecond);
  c.rate_hz = 300.0;  // 3333333.33 ns: rejected
  EXPECT_THROW(ImuModel(c, kSecond, {}, 1), InvalidArgument);
}

TEST(ImuModel, LowpassIsZeroPhaseWithUnitGainAndRejectsAliases) {
  const ImuModel model(ImuConfig{}, kSecond, {}, 1);
  const std::vector<double>& h = model.firTaps();
  ASSERT_EQ(h.size(), 201u);  // 0.1 s half width at 1 kHz
  double sum = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    sum += h[i];
    EXPECT_DOUBLE_EQ(h[i], h[h.size() - 1 - i]);  // symmetric: zero phase
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  const auto gain = [&](double f_hz) {
    double re = 0.0, im = 0.0;
    const double fs = model.internalRateHz();
    for (std::size_t i = 0; i < h.size(); ++i) {
      const double n = static_cast<double>(i) - 100.0;
      re += h[i] * std::cos(2.0 * kPi * f_hz * n / fs);
      im += h[i] * std::sin(2.0 * kPi * f_hz * n / fs);
    }
    return std::hypot(re, im);
  };
  EXPECT_NEAR(gain(5.0), 1.0, 1e-3);  // gait band passes unchanged
  EXPECT_NEAR(gain(20.0), 1.0, 2e-3);
  EXPECT_LT(gain(60.0), 1e-3);  // above the 50 Hz Nyquist of the output: < -60 dB
  EXPECT_LT(gain(150.0), 1e-4);
}

TEST(ImuModel, FilteredRotationRateMatchesSlowMotionAndRemovesFastVibration) {
  // omega_z = 0.5 sin(2 pi 2 t) + 0.5 sin(2 pi 250 t): the 250 Hz part would alias at 100 Hz.
  ImuConfig c = noiseFree(SensorConfig{}).imu;
  const ImuModel model(c, 4 * kSecond, {}, 1);
  const ImuKinematicsFn fn = [](TimeNs t) {
    const double ts = static_cast<double>(t) * 1e-9;
    const double yaw = -0.5 / (2 * kPi * 2) * std::cos(2 * kPi * 2 * ts) -
                       0.5 / (2 * kPi * 250) * std::cos(2 * kPi * 250 * ts);
    ImuKinematics k;
    k.R_world_body = so3::rotZ(yaw);
    k.v_world_body = Eigen::Vector3d(0, 0, -9.81 * ts);  // free fall: zero specific force
    return k;
  };
  for (const ImuSample& s : collect(model, fn)) {
    const double ts = static_cast<double>(s.t_ns) * 1e-9;
    EXPECT_NEAR(s.gyro_rad_s.z(), 0.5 * std::sin(2 * kPi * 2 * ts), 3e-4) << ts;
    EXPECT_NEAR(s.gyro_rad_s.head<2>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(s.accel_m_s2.norm(), 0.0, 1e-9);
  }
}

TEST(ImuModel, AccelerometerIntegratesExactlyToTheVelocityChange) {
  // A sharp velocity step (1 mm/s over 2 ms, smoothstep) along world x, body level:
  // the sum of the samples times dt is the velocity change, whatever the sampling phase.
  ImuConfig c = noiseFree(SensorConfig{}).imu;
  const ImuModel model(c, 2 * kSecond, {}, 1);
  const ImuKinematicsFn fn = [](TimeNs t) {
    const double u = std::clamp((static_cast<double>(t) * 1e-9 - 1.0003) / 0.002, 0.0, 1.0);
    ImuKinematics k;
    k.v_world_body.x() = 1e-3 * u * u * (3.0 - 2.0 * u);
    return k;
  };
  double dv = 0.0;
  for (const ImuSample& s : collect(model, fn)) dv += s.accel_m_s2.x() * 0.01;
  // Exact up to the FIR's polyphase gain error (its stopband leakage at multiples of 100 Hz).
  EXPECT_NEAR(dv, 1e-3, 1e-3 * 5e-5);
}

TEST(ImuModel, WhiteNoiseMatchesTheConfiguredDensity) {
  ImuConfig c;
  c.gyro_random_walk = 0.0;
  c.accel_random_walk = 0.0;
  const ImuModel model(c, 600 * kSecond, {}, 7);  // 60001 samples
  const std::vector<ImuSample> s = collect(model, staticBody(Eigen::Matrix3d::Identity()));
  const Stats g = stats(s, [](const ImuSample& x) { return x.gyro_rad_s; });
  const Stats a = stats(s, [](const ImuSample& x) { return x.accel_m_s2; });
  const double sigma_g = c.gyro_noise_density * std::sqrt(c.rate_hz);
  const double sigma_a = c.accel_noise_density * std::sqrt(c.rate_hz);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(g.std[i], sigma_g, 0.1 * sigma_g) << i;
    EXPECT_NEAR(a.std[i], sigma_a, 0.1 * sigma_a) << i;
    // The mean is the configured bias (standard error ~ sigma / 245).
    EXPECT_NEAR(g.mean[i], c.gyro_bias_initial_rad_s[i], 5.0 * sigma_g / std::sqrt(60001.0));
  }
  EXPECT_NEAR(a.mean.z(), 9.81 + c.accel_bias_initial_m_s2.z(), 5.0 * sigma_a / std::sqrt(60001.0));
}

TEST(ImuModel, BiasRandomWalkMatchesTheConfiguredDensity) {
  const ImuConfig c;
  const ImuModel model(c, 600 * kSecond, {}, 3);
  double sg = 0.0, sa = 0.0;
  const std::size_t n = model.numSamples() - 1;
  for (std::size_t k = 0; k < n; ++k) {
    sg += (model.biasAtSample(k + 1).gyro_rad_s - model.biasAtSample(k).gyro_rad_s).squaredNorm();
    sa += (model.biasAtSample(k + 1).accel_m_s2 - model.biasAtSample(k).accel_m_s2).squaredNorm();
  }
  const double dt = 1.0 / c.rate_hz;
  EXPECT_NEAR(std::sqrt(sg / (3.0 * n)), c.gyro_random_walk * std::sqrt(dt),
              0.1 * c.gyro_random_walk * std::sqrt(dt));
  EXPECT_NEAR(std::sqrt(sa / (3.0 * n)), c.accel_random_walk * std::sqrt(dt),
              0.1 * c.accel_random_walk * std::sqrt(dt));
  // The first sample carries the configured initial biases; between samples the bias is linear.
  EXPECT_EQ(model.biasAtSample(0).gyro_rad_s, c.gyro_bias_initial_rad_s);
  EXPECT_EQ(model.biasAt(0).accel_m_s2, c.accel_bias_initial_m_s2);
  EXPECT_EQ(model.biasAt(50 * model.periodNs()).gyro_rad_s, model.biasAtSample(50).gyro_rad_s);
  const ImuBias mid = model.biasAt(50 * model.periodNs() + model.periodNs() / 2);
  EXPECT_NEAR((mid.accel_m_s2 -
               0.5 * (model.biasAtSample(50).accel_m_s2 + model.biasAtSample(51).accel_m_s2))
                  .norm(),
              0.0, 1e-15);
}

TEST(ImuModel, SameSeedSameSamplesOtherSeedOtherNoise) {
  const ImuConfig c;
  const auto run = [&](std::uint64_t seed) {
    return collect(ImuModel(c, 2 * kSecond, {kSecond}, seed),
                   staticBody(Eigen::Matrix3d::Identity()));
  };
  const std::vector<ImuSample> a = run(11), b = run(11), d = run(12);
  ASSERT_EQ(a.size(), b.size());
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].accel_m_s2, b[i].accel_m_s2);
    EXPECT_EQ(a[i].gyro_rad_s, b[i].gyro_rad_s);
    differ += a[i].accel_m_s2 != d[i].accel_m_s2 ? 1 : 0;
  }
  EXPECT_EQ(differ, static_cast<int>(a.size()));
}

TEST(ImuModel, TouchdownVibrationRingsWithZeroNetVelocity) {
  ImuConfig c = noiseFree(SensorConfig{}).imu;
  c.vibration.amplitude_m_s2 = 3.0;
  const TimeNs td = kSecond / 2;
  const ImuModel model(c, 2 * kSecond, {td, td + 1'000'000 /* merged */}, 5);
  EXPECT_EQ(model.vibrationAt(td - 1).norm(), 0.0);
  const double a0 = model.vibrationAt(td).norm();
  EXPECT_GT(a0, 0.5);
  EXPECT_LT(a0, 3.0 * 2.0);  // one event (the second touchdown merged), jitter < 5 sigma
  // The closed-form integral matches a numerical one and returns to 0 (a plain damped sine
  // would leave A / omega ~ 17 mm/s).
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  const TimeNs dt = 10'000;  // 10 us
  double max_diff = 0.0;
  for (TimeNs t = td; t < td + kSecond / 2; t += dt) {
    v += 0.5 * (model.vibrationAt(t) + model.vibrationAt(t + dt)) * 1e-5;
    max_diff = std::max(max_diff, (v - model.vibrationVelocityAt(t + dt)).norm());
  }
  EXPECT_LT(max_diff, 1e-6);  // trapezoid error of the numerical integral
  EXPECT_LT(v.norm(), 1e-6);
  EXPECT_LT(model.vibrationAt(td + kSecond / 2).norm(), 1e-6);
  // In the IMU output the ringing averages out exactly.
  const std::vector<ImuSample> s = collect(model, staticBody(Eigen::Matrix3d::Identity()));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double peak = 0.0;
  for (const ImuSample& x : s) {
    sum += (x.accel_m_s2 - Eigen::Vector3d(0, 0, 9.81)) * 0.01;
    peak = std::max(peak, (x.accel_m_s2 - Eigen::Vector3d(0, 0, 9.81)).norm());
  }
  EXPECT_LT(sum.norm(), 1e-6);
  EXPECT_GT(peak, 0.3);
}

TEST(EncoderModel, NoiseMatchesConfigAndFallsBackToRobotNoise) {
  EncoderConfig c;
  EncoderModel robot_noise(c, 0.002, 1);
  EXPECT_EQ(robot_noise.positionNoiseRad(), 0.002);
  c.position_noise_rad = 0.004;
  EncoderModel model(c, 0.002, 1);
  EXPECT_EQ(model.positionNoiseRad(), 0.004);
  EXPECT_EQ(model.periodNs(), 2'500'000);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(12, -1.0, 1.0);
  const Eigen::VectorXd dq = Eigen::VectorXd::Zero(12);
  double s2 = 0.0, v2 = 0.0, f2 = 0.0;
  const int n = 4000;
  std::array<Eigen::Vector3d, kNumLegs> f;
  for (auto& x : f) x = Eigen::Vector3d(1, 2, 100);
  for (int k = 0; k < n; ++k) {
    const JointState js = model.measureJoints(k, q, dq);
    ASSERT_EQ(js.position_rad.size(), 12);
    s2 += (js.position_rad - q).squaredNorm();
    v2 += js.velocity_rad_s.squaredNorm();
    const FootForces ff = model.measureForces(k, f);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      f2 += (ff.force_body_N[static_cast<std::size_t>(leg)] - f[static_cast<std::size_t>(leg)])
                .squaredNorm();
    }
  }
  EXPECT_NEAR(std::sqrt(s2 / (12.0 * n)), 0.004, 0.0004);
  EXPECT_NEAR(std::sqrt(v2 / (12.0 * n)), c.velocity_noise_rad_s, 0.1 * c.velocity_noise_rad_s);
  EXPECT_NEAR(std::sqrt(f2 / (12.0 * n)), c.foot_force_noise_N, 0.1 * c.foot_force_noise_N);
  c.rate_hz = 50.0;
  EXPECT_THROW(EncoderModel(c, 0.0, 1), InvalidArgument);
}

TEST(CameraRig, MountGivesForwardLookingPitchedDownStereo) {
  const CameraRigConfig c;
  // Base = body for this check.
  const CameraRig rig(c, Se3::identity());
  const Se3& T0 = rig.T_body_cam(0);
  const Se3& T1 = rig.T_body_cam(1);
  const double pitch = 10.0 * kPi / 180.0;
  // Optical axis: forward and 10 deg down; image x: to the right (-y).
  EXPECT_NEAR((T0.rotation().col(2) - Eigen::Vector3d(std::cos(pitch), 0, -std::sin(pitch))).norm(),
              0.0, 1e-12);
  EXPECT_NEAR((T0.rotation().col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(
      (T0.rotation().col(1) - Eigen::Vector3d(-std::sin(pitch), 0, -std::cos(pitch))).norm(), 0.0,
      1e-12);
  EXPECT_NEAR((T0.translation() - c.p_base_cam0_m).norm(), 0.0, 1e-15);
  // cam1 = cam0 + 5 cm along cam0's x.
  const Eigen::Vector3d p_cam0_cam1 = T0.inverse() * T1.translation();
  EXPECT_NEAR((p_cam0_cam1 - Eigen::Vector3d(0.05, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((T0.rotation() - T1.rotation()).norm(), 0.0, 1e-15);
  // With a body != base the mount composes: T_body_cam0 = T_body_base * T_base_cam0.
  const Se3 T_body_base(so3::expQuat(Eigen::Vector3d(0, 0, -kPi / 2)),
                        Eigen::Vector3d(0.1, 0.2, 0.3));
  const CameraRig rig2(c, T_body_base);
  EXPECT_NEAR((rig2.T_body_cam(0).matrix() - (T_body_base * T0).matrix()).norm(), 0.0, 1e-12);
}

TEST(CameraRig, ExposureTimesSpanTheExposure) {
  CameraRigConfig c;
  EXPECT_EQ(CameraRig(c, Se3()).exposureTimes(1000), std::vector<TimeNs>{1000});
  c.blur_samples = 5;
  c.exposure_s = 0.008;
  const std::vector<TimeNs> t = CameraRig(c, Se3()).exposureTimes(kSecond);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t.front(), kSecond - 4'000'000);
  EXPECT_EQ(t[2], kSecond);
  EXPECT_EQ(t.back(), kSecond + 4'000'000);
  EXPECT_EQ(CameraRig(c, Se3()).periodNs(), 50'000'000);
}

TEST(CameraRig, PixelNoiseHasTheConfiguredStdAndIsReproducible) {
  const World world = World::generate(WorldConfig{}, 1);
  const Renderer renderer(world, RenderConfig{});
  CameraRigConfig c;
  c.pixel_noise_std = 0.0;
  const CameraRig clean_rig(c, Se3());
  c.pixel_noise_std = 2.0;
  const CameraRig rig(c, Se3());
  const std::vector<Se3> pose{Se3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 0.6))};
  const cv::Mat clean = clean_rig.renderView(renderer, pose, 0, 9, 0);
  const cv::Mat noisy = rig.renderView(renderer, pose, 0, 9, 0);
  ASSERT_EQ(noisy.type(), CV_8UC1);
  ASSERT_EQ(noisy.cols, 640);
  ASSERT_EQ(noisy.rows, 480);
  double s2 = 0.0;
  int n = 0;
  for (int r = 0; r < clean.rows; ++r) {
    for (int col = 0; col < clean.cols; ++col) {
      const int v = clean.at<std::uint8_t>(r, col);
      if (v < 10 || v > 245) continue;  // clamping changes the statistics there
      const double d = noisy.at<std::uint8_t>(r, col) - v;
      s2 += d * d;
      ++n;
    }
  }
  ASSERT_GT(n, 100000);
  // Rounding to integers adds 1/12 gray level^2 of variance.
  EXPECT_NEAR(std::sqrt(s2 / n), std::sqrt(4.0 + 1.0 / 12.0), 0.1);
  // Same seed and frame: the same bytes; the other camera or frame: other noise.
  const cv::Mat again = rig.renderView(renderer, pose, 0, 9, 0);
  EXPECT_EQ(cv::norm(noisy, again, cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(noisy, rig.renderView(renderer, pose, 0, 9, 1), cv::NORM_L1), 0.0);
  const auto [left, right] = rig.renderStereo(renderer, pose, 9, 0);
  EXPECT_EQ(cv::norm(left, noisy, cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(right, rig.renderView(renderer, pose, 1, 9, 0), cv::NORM_L1), 0.0);
}

TEST(CameraRig, NormalQuantile) {
  EXPECT_NEAR(normalQuantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normalQuantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normalQuantile(0.001), -3.090232306167813, 1e-11);
  EXPECT_NEAR(normalQuantile(0.2) + normalQuantile(0.8), 0.0, 1e-13);
}

TEST(SensorConfig, NoiseFreeSwitchesEverySourceOffAndPeriodsAreWholeNs) {
  const SensorConfig c = noiseFree(SensorConfig{});
  EXPECT_EQ(c.camera.pixel_noise_std, 0.0);
  EXPECT_EQ(c.imu.gyro_noise_density + c.imu.accel_noise_density + c.imu.gyro_random_walk +
                c.imu.accel_random_walk + c.imu.vibration.amplitude_m_s2,
            0.0);
  EXPECT_EQ(c.imu.gyro_bias_initial_rad_s.norm() + c.imu.accel_bias_initial_m_s2.norm(), 0.0);
  EXPECT_EQ(c.encoders.position_noise_rad + c.encoders.velocity_noise_rad_s +
                c.encoders.foot_force_noise_N,
            0.0);
  EXPECT_EQ(periodNs(400.0, "x"), 2'500'000);
  EXPECT_THROW(periodNs(0.0, "x"), InvalidArgument);
  EXPECT_THROW(periodNs(30.0, "x"), InvalidArgument);
}

}  // namespace
}  // namespace walkvio::sim
