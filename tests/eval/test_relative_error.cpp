#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walkvio/core/math.hpp"
#include "walkvio/core/so3.hpp"
#include "walkvio/eval/relative_error.hpp"

namespace walkvio::eval {
namespace {

// The tool's O(n^2) search, written plainly, as the reference for the O(n log n) version.
std::vector<std::size_t> bruteForceComparisons(const std::vector<double>& d, double length,
                                               double max_diff) {
  std::vector<std::size_t> out;
  for (std::size_t idx = 0; idx < d.size(); ++idx) {
    std::size_t best = d.size();
    double error = max_diff;
    for (std::size_t i = idx; i < d.size(); ++i) {
      if (std::abs(d[i] - (d[idx] + length)) < error) {
        best = i;
        error = std::abs(d[i] - (d[idx] + length));
      }
    }
    if (best != d.size()) out.push_back(best);
  }
  return out;
}

TEST(ComparisonIndices, EqualsTheToolsSearchIncludingStandstillsAndGaps) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> step(0.0, 0.1);
  std::bernoulli_distribution standstill(0.2), jump(0.01);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> d{0.0};
    for (int i = 1; i < 400; ++i) {
      double s = standstill(rng) ? 0.0 : step(rng);
      if (jump(rng)) s += 3.0;  // a gap: some start poses have no end pose
      d.push_back(d.back() + s);
    }
    for (const double length : {0.5, 2.0, 5.0}) {
      EXPECT_EQ(comparisonIndices(d, length, 0.2 * length),
                bruteForceComparisons(d, length, 0.2 * length));
    }
  }
}

TEST(TruncateTo2Decimals, Truncates) {
  EXPECT_DOUBLE_EQ(truncateTo2Decimals(9.1747249), 9.17);
  EXPECT_DOUBLE_EQ(truncateTo2Decimals(45.873), 45.87);
}

TEST(RelativeErrors, ZeroForAPerfectEstimateAndScaleDriftShows) {
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Matrix3d> R;
  for (int i = 0; i < 200; ++i) {
    const double a = 0.05 * i;
    p.emplace_back(3.0 * std::cos(a), 3.0 * std::sin(a), 0.0);
    R.push_back(so3::rotZ(a + kPi / 2));
  }
  const std::vector<double> d = distancesFromStart(p);
  const RelativeErrors same = computeRelativeErrors(p, R, p, R, d, 5.0, 1.0);
  ASSERT_GT(same.trans_m.size(), 10U);
  for (const double e : same.trans_m) EXPECT_LT(e, 1e-12);
  for (const double e : same.rot_deg) EXPECT_LT(e, 1e-5);

  // An estimate 10 % too large has a relative error of 10 % of the sub-trajectory's chord.
  std::vector<Eigen::Vector3d> p_big;
  for (const auto& x : p) p_big.push_back(1.1 * x);
  const RelativeErrors big = computeRelativeErrors(p_big, R, p, R, d, 5.0, 1.0);
  const std::vector<std::size_t> ends = comparisonIndices(d, 5.0, 1.0);
  for (std::size_t i = 0; i < big.trans_m.size(); ++i) {
    EXPECT_NEAR(big.trans_m[i], 0.1 * (p[ends[i]] - p[i]).norm(), 1e-9);
  }
  // With the alignment scale 1/1.1 the drift is compensated.
  const RelativeErrors compensated = computeRelativeErrors(p_big, R, p, R, d, 5.0, 1.0 / 1.1);
  for (const double e : compensated.trans_m) EXPECT_LT(e, 1e-9);
  EXPECT_TRUE(computeRelativeErrors(p, R, p, R, d, 1000.0, 1.0).trans_m.empty());
}

}  // namespace
}  // namespace walkvio::eval
