#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "scenario.hpp"
#include "walkvio/core/so3.hpp"
#include "walkvio/imu/preintegration.hpp"

namespace walkvio::imu {
namespace {

using testing::Scenario;

constexpr TimeNs kMs = 1'000'000;

Preintegration preintegrate(const std::vector<ImuSample>& samples, const Eigen::Vector3d& ba,
                            const Eigen::Vector3d& bg, const ImuNoise& noise = {}) {
  Preintegration pre(samples.front(), ba, bg, noise);
  for (std::size_t k = 1; k < samples.size(); ++k) {
    EXPECT_EQ(pre.integrate(samples[k]), IntegrateStatus::kOk);
  }
  return pre;
}

std::vector<ImuSample> scenarioSamples(const Scenario& s, TimeNs t0, TimeNs t1, TimeNs step) {
  std::vector<ImuSample> out;
  for (TimeNs t = t0; t <= t1; t += step) out.push_back(s.imu(t));
  return out;
}

TEST(Preintegration, NoiseFreeMatchesTheTrueRelativeMotionOverOneSecond) {
  const Scenario s;
  const TimeNs t0 = 2000 * kMs, t1 = 3000 * kMs;
  // 400 Hz: the midpoint (trapezoid) rule's rotation error is ~dt^2/12 (w'(t1) - w'(t0)), 1.1e-5
  // rad at 200 Hz for this wobble (1.8 Hz, 0.03 rad roll), 2.7e-6 rad at 400 Hz.
  const Preintegration pre = preintegrate(scenarioSamples(s, t0, t1, 2500000),
                                          Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const double ti = nsToSeconds(t0), tj = nsToSeconds(t1), T = tj - ti;
  const Eigen::Matrix3d Ri = s.R(ti);
  const Eigen::Vector3d dp_true =
      Ri.transpose() * (s.p(tj) - s.p(ti) - s.v(ti) * T - 0.5 * s.g_world * T * T);
  const Eigen::Vector3d dv_true = Ri.transpose() * (s.v(tj) - s.v(ti) - s.g_world * T);
  const Eigen::Matrix3d dR_true = Ri.transpose() * s.R(tj);
  EXPECT_NEAR(pre.deltaTimeS(), 1.0, 1e-12);
  EXPECT_LT((pre.deltaP() - dp_true).norm(), 1e-4);
  EXPECT_LT((pre.deltaV() - dv_true).norm(), 1e-4);
  EXPECT_LT(so3::log(Eigen::Matrix3d(dR_true.transpose() * pre.deltaQ().toRotationMatrix())).norm(),
            1e-5);
}

TEST(Preintegration, IrregularSampleTimesGiveTheSameDeltas) {
  const Scenario s;
  std::vector<ImuSample> irregular;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<TimeNs> jitter(2 * kMs, 6 * kMs);
  for (TimeNs t = 0; t < 1000 * kMs; t += jitter(rng)) irregular.push_back(s.imu(t));
  irregular.push_back(s.imu(1000 * kMs));
  const auto regular = scenarioSamples(s, 0, 1000 * kMs, 1 * kMs);
  const Preintegration a =
      preintegrate(irregular, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const Preintegration b = preintegrate(regular, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_LT((a.deltaP() - b.deltaP()).norm(), 1e-4);
  EXPECT_LT((a.deltaV() - b.deltaV()).norm(), 1e-4);
  EXPECT_LT(a.deltaQ().angularDistance(b.deltaQ()), 1e-5);
}

TEST(Preintegration, RefusesBadSamplesAndKeepsItsState) {
  const Scenario s;
  Preintegration pre(s.imu(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ImuNoise{});
  ASSERT_EQ(pre.integrate(s.imu(5 * kMs)), IntegrateStatus::kOk);
  const Eigen::Vector3d dp = pre.deltaP();
  EXPECT_EQ(pre.integrate(s.imu(5 * kMs)), IntegrateStatus::kNonIncreasingTime);
  EXPECT_EQ(pre.integrate(s.imu(1 * kMs)), IntegrateStatus::kNonIncreasingTime);
  ImuSample nan_sample = s.imu(10 * kMs);
  nan_sample.accel_m_s2.x() = std::nan("");
  EXPECT_EQ(pre.integrate(nan_sample), IntegrateStatus::kNonFinite);
  EXPECT_EQ(pre.deltaP(), dp);
  EXPECT_EQ(pre.samples().size(), 2U);
}

/// The 9-dim difference [dp, dtheta, dv] of two preintegrations (b relative to a).
Eigen::Matrix<double, 9, 1> deltaDifference(
    const Eigen::Vector3d& dp_a, const Eigen::Quaterniond& q_a, const Eigen::Vector3d& dv_a,
    const Eigen::Vector3d& dp_b, const Eigen::Quaterniond& q_b, const Eigen::Vector3d& dv_b) {
  Eigen::Matrix<double, 9, 1> e;
  e << dp_b - dp_a, so3::log(Eigen::Quaterniond(q_a.conjugate() * q_b)), dv_b - dv_a;
  return e;
}

TEST(Preintegration, BiasJacobiansEqualCentralDifferencesOfReintegration) {
  const Scenario s;
  const auto samples = scenarioSamples(s, 0, 800 * kMs, 5 * kMs);
  const Eigen::Vector3d ba(0.05, -0.03, 0.08), bg(0.004, -0.002, 0.003);
  const Preintegration pre = preintegrate(samples, ba, bg);
  const double h = 1e-5;
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
    d(k) = h;
    const Preintegration plus = preintegrate(samples, ba + d.head<3>(), bg + d.tail<3>());
    const Preintegration minus = preintegrate(samples, ba - d.head<3>(), bg - d.tail<3>());
    const Eigen::Matrix<double, 9, 1> numeric =
        (deltaDifference(pre.deltaP(), pre.deltaQ(), pre.deltaV(), plus.deltaP(), plus.deltaQ(),
                         plus.deltaV()) -
         deltaDifference(pre.deltaP(), pre.deltaQ(), pre.deltaV(), minus.deltaP(), minus.deltaQ(),
                         minus.deltaV())) /
        (2.0 * h);
    const Eigen::Matrix<double, 9, 1> analytic = pre.jacobian().block<9, 1>(0, kBa + k);
    EXPECT_LT((numeric - analytic).norm(), 1e-6 * std::max(1.0, analytic.norm()))
        << "bias component " << k << "\nnumeric  " << numeric.transpose() << "\nanalytic "
        << analytic.transpose();
  }
}

TEST(Preintegration, FirstOrderBiasCorrectionMatchesReintegrationForSmallChanges) {
  const Scenario s;
  const auto samples = scenarioSamples(s, 0, 1000 * kMs, 5 * kMs);
  const Eigen::Vector3d ba0 = Eigen::Vector3d::Zero(), bg0 = Eigen::Vector3d::Zero();
  const Preintegration pre = preintegrate(samples, ba0, bg0);
  const Eigen::Vector3d ba(0.02, -0.01, 0.015), bg(0.002, 0.001, -0.0015);
  const Preintegration reint = preintegrate(samples, ba, bg);
  const Eigen::Vector3d dp_change = reint.deltaP() - pre.deltaP();
  // Residual of the first-order correction is second order: < 2 % of the change it corrects.
  EXPECT_LT((pre.correctedDeltaP(ba, bg) - reint.deltaP()).norm(), 0.02 * dp_change.norm());
  EXPECT_LT((pre.correctedDeltaV(ba, bg) - reint.deltaV()).norm(),
            0.02 * (reint.deltaV() - pre.deltaV()).norm());
  EXPECT_LT(pre.correctedDeltaQ(bg).angularDistance(reint.deltaQ()),
            0.02 * pre.deltaQ().angularDistance(reint.deltaQ()));
  // repropagate() lands exactly on the re-integration.
  Preintegration moved = pre;
  EXPECT_TRUE(moved.needsRepropagation(ba, Eigen::Vector3d(0.02, 0, 0)));
  EXPECT_FALSE(moved.needsRepropagation(ba, bg));
  moved.repropagate(ba, bg);
  EXPECT_LT((moved.deltaP() - reint.deltaP()).norm(), 1e-15);
}

/// Wilson-Hilferty approximation of the chi-square quantile with k dof at standard-normal z.
double chiSquareQuantile(double k, double z) {
  const double c = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - c + z * std::sqrt(c), 3.0);
}

TEST(Preintegration, CovarianceIsConsistentOverMonteCarloRuns) {
  // 500 runs of 1 s at 200 Hz with BMI055-class noise (densities inflated x5 to dominate the
  // midpoint discretization error) and bias random walk. The average NEES of [dp, dtheta, dv]
  // must lie within its two-sided 95 % chi-square bounds for 500 x 9 dof.
  const Scenario s;
  ImuNoise noise;
  noise.accel_noise_density = 5 * 1.5e-3;
  noise.gyro_noise_density = 5 * 2.4e-4;
  noise.accel_random_walk = 5 * 3.0e-3;
  noise.gyro_random_walk = 5 * 2.0e-5;
  const TimeNs step = 5 * kMs;
  const double dt = nsToSeconds(step);
  const auto clean = scenarioSamples(s, 0, 1000 * kMs, step);
  const Eigen::Vector3d ba0(0.1, -0.05, 0.2), bg0(0.01, 0.005, -0.008);
  const Preintegration truth =
      preintegrate(clean, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());

  std::mt19937_64 rng(2024);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto randn3 = [&] { return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)); };
  const int runs = 500;
  double nees_sum = 0.0;
  for (int run = 0; run < runs; ++run) {
    std::vector<ImuSample> noisy = clean;
    Eigen::Vector3d ba = ba0, bg = bg0;
    for (ImuSample& sample : noisy) {
      sample.accel_m_s2 += ba + noise.accel_noise_density / std::sqrt(dt) * randn3();
      sample.gyro_rad_s += bg + noise.gyro_noise_density / std::sqrt(dt) * randn3();
      ba += noise.accel_random_walk * std::sqrt(dt) * randn3();
      bg += noise.gyro_random_walk * std::sqrt(dt) * randn3();
    }
    const Preintegration est = preintegrate(noisy, ba0, bg0, noise);
    const Eigen::Matrix<double, 9, 1> e = deltaDifference(
        truth.deltaP(), truth.deltaQ(), truth.deltaV(), est.deltaP(), est.deltaQ(), est.deltaV());
    const Eigen::Matrix<double, 9, 9> P = est.covariance().topLeftCorner<9, 9>();
    nees_sum += e.dot(P.ldlt().solve(e));
  }
  const double mean_nees = nees_sum / runs;
  const double dof = 9.0 * runs;
  EXPECT_GT(mean_nees, chiSquareQuantile(dof, -1.96) / runs);
  EXPECT_LT(mean_nees, chiSquareQuantile(dof, 1.96) / runs);
  RecordProperty("mean_nees", std::to_string(mean_nees));
  std::cout << "mean NEES over " << runs << " runs: " << mean_nees << " (dof 9, bounds "
            << chiSquareQuantile(dof, -1.96) / runs << " .. " << chiSquareQuantile(dof, 1.96) / runs
            << ")\n";
}

}  // namespace
}  // namespace walkvio::imu

namespace walkvio::imu {
namespace {

TEST(Preintegration, AGapInTheSamplesInflatesTheCovariance) {
  const testing::Scenario s;
  Preintegration regular(s.imu(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ImuNoise{});
  Preintegration gapped(s.imu(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ImuNoise{});
  for (TimeNs t = kMs * 5; t <= 500 * kMs; t += 5 * kMs) {
    regular.integrate(s.imu(t));
    if (t <= 100 * kMs || t >= 400 * kMs) gapped.integrate(s.imu(t));  // 0.3 s missing
  }
  // Velocity sigma over the gap ~ gap_accel_sigma * 0.3 s = 0.6 m/s, far above the regular one.
  const double sigma_v_regular = std::sqrt(regular.covariance()(kV, kV));
  const double sigma_v_gapped = std::sqrt(gapped.covariance()(kV, kV));
  EXPECT_LT(sigma_v_regular, 0.01);
  EXPECT_GT(sigma_v_gapped, 0.3);
  EXPECT_GT(std::sqrt(gapped.covariance()(kR, kR)), 0.05);
}

}  // namespace
}  // namespace walkvio::imu

namespace walkvio::imu {
namespace {

TEST(Preintegration, ASingleIntervalHasAnInvertibleCovariance) {
  // One interval (e.g. two samples around a gap): the position/velocity block must not be
  // singular, else its information matrix explodes.
  const testing::Scenario s;
  Preintegration pre(s.imu(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ImuNoise{});
  ASSERT_EQ(pre.integrate(s.imu(50 * kMs), 0.3), IntegrateStatus::kOk);
  const Eigen::SelfAdjointEigenSolver<Matrix15d> es(pre.covariance());
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  const Eigen::Matrix<double, 9, 9> P9 = pre.covariance().topLeftCorner<9, 9>();
  EXPECT_LT((P9 * P9.inverse() - Eigen::Matrix<double, 9, 9>::Identity()).norm(), 1e-6);
}

}  // namespace
}  // namespace walkvio::imu
