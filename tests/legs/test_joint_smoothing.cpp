#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walkvio/legs/joint_smoothing.hpp"

namespace walkvio::legs {
namespace {

constexpr TimeNs kPeriodNs = 2'500'000;  // 400 Hz
constexpr TimeNs kHalfWindowNs = 12'500'000;
constexpr TimeNs kMaxGapNs = 50'000'000;

/// q(t) = (0.3 + 2 t - 1.5 t^2 + 4 t^3, -1 + 0.5 t), t in s.
Eigen::VectorXd cubic(TimeNs t_ns) {
  const double t = nsToSeconds(t_ns);
  return Eigen::Vector2d(0.3 + 2.0 * t - 1.5 * t * t + 4.0 * t * t * t, -1.0 + 0.5 * t);
}

std::deque<JointState> samples(TimeNs t0, TimeNs t1, double noise_rad, std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::deque<JointState> out;
  for (TimeNs t = t0; t <= t1; t += kPeriodNs) {
    JointState s;
    s.t_ns = t;
    s.position_rad = cubic(t);
    if (rng) s.position_rad += noise_rad * Eigen::Vector2d(n(*rng), n(*rng));
    out.push_back(s);
  }
  return out;
}

TEST(JointSmoothing, RecoversCubicMotionAtTheCentreOfASymmetricWindow) {
  const auto data = samples(0, 200'000'000, 0.0, nullptr);
  for (const TimeNs t : {50'000'000LL, 100'000'000LL, 150'000'000LL}) {
    const auto fit = smoothJointPositions(data, t, kHalfWindowNs, kMaxGapNs);
    ASSERT_TRUE(fit) << t;
    EXPECT_LT((fit->position_rad - cubic(t)).norm(), 1e-12) << t;
    // 11 samples: the fit's noise is sigma sqrt(sum w^2), well below one sample's.
    EXPECT_GT(fit->noise_scale, 0.3);
    EXPECT_LT(fit->noise_scale, 0.5);
  }
  // Between samples (asymmetric set): the cubic's bias stays below 1e-6 rad over 25 ms.
  const auto off = smoothJointPositions(data, 101'250'000, kHalfWindowNs, kMaxGapNs);
  ASSERT_TRUE(off);
  EXPECT_LT((off->position_rad - cubic(101'250'000)).norm(), 1e-6);
}

TEST(JointSmoothing, NoiseScaleMatchesTheSpreadOfTheFit) {
  std::mt19937 rng(11);
  const double sigma = 1e-3;
  const TimeNs t = 100'000'000;
  double sum_sq = 0.0, scale = 0.0;
  const int trials = 2000;
  for (int k = 0; k < trials; ++k) {
    const auto fit = smoothJointPositions(samples(0, 200'000'000, sigma, &rng), t, kHalfWindowNs,
                                          kMaxGapNs);
    ASSERT_TRUE(fit);
    sum_sq += (fit->position_rad - cubic(t)).squaredNorm() / 2.0;
    scale = fit->noise_scale;
  }
  const double spread = std::sqrt(sum_sq / trials);
  EXPECT_NEAR(spread, scale * sigma, 0.05 * scale * sigma);
}

TEST(JointSmoothing, RefusesOneSidedSparseOrGappedSamples) {
  const auto data = samples(0, 100'000'000, 0.0, nullptr);
  // The window reaches past the last sample: one-sided.
  EXPECT_FALSE(smoothJointPositions(data, 98'000'000, kHalfWindowNs, kMaxGapNs));
  EXPECT_FALSE(smoothJointPositions(data, 1'000'000, kHalfWindowNs, kMaxGapNs));
  // Too few samples in the window.
  EXPECT_FALSE(smoothJointPositions(data, 50'000'000, 3'000'000, kMaxGapNs));
  EXPECT_FALSE(smoothJointPositions(data, 50'000'000, 0, kMaxGapNs));
  EXPECT_FALSE(smoothJointPositions({}, 50'000'000, kHalfWindowNs, kMaxGapNs));
  // A gap longer than max_gap inside the window.
  auto gapped = data;
  gapped.erase(gapped.begin() + 18, gapped.begin() + 22);  // 47.5 .. 52.5 ms missing
  EXPECT_FALSE(smoothJointPositions(gapped, 50'000'000, kHalfWindowNs, 5'000'000));
  EXPECT_TRUE(smoothJointPositions(gapped, 50'000'000, kHalfWindowNs, kMaxGapNs));
  // Samples of different sizes.
  auto mixed = data;
  mixed[20].position_rad = Eigen::Vector3d::Zero();
  EXPECT_FALSE(smoothJointPositions(mixed, 50'000'000, kHalfWindowNs, kMaxGapNs));
}

}  // namespace
}  // namespace walkvio::legs
