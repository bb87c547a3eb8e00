// An estimate with repeated stamps (a SLAM system writes a second pose for a stamp after a
// relocalization) is evaluated as the rpg trajectory evaluation tool does it: every pair of an
// estimate pose and a ground-truth pose closer than max_dt is a candidate, candidates are taken in
// order of increasing |dt| (ties: lower estimate index, then lower ground-truth index), each pose
// at most once. The test applies that rule by brute force over all pairs, builds the estimate the
// rule pairs up (each matched estimate pose stamped exactly with its ground-truth stamp, so any
// association pairs it the same way), and expects the same figures from both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>
#include <utility>
#include <vector>

#include "../support/fixtures.hpp"
#include "walkvio/core/math.hpp"
#include "walkvio/core/so3.hpp"
#include "walkvio/eval/evaluate.hpp"
#include "walkvio/io/trajectory_io.hpp"

namespace walkvio::eval {
namespace {

constexpr TimeNs kMs = 1'000'000;

/// The rpg rule over all pairs (no search, no sortedness assumption).
std::vector<std::pair<std::size_t, std::size_t>> bruteForcePairs(
    const std::vector<StampedPose>& est, const std::vector<StampedPose>& gt, TimeNs max_dt_ns) {
  std::vector<std::tuple<TimeNs, std::size_t, std::size_t>> candidates;
  for (std::size_t a = 0; a < est.size(); ++a) {
    for (std::size_t b = 0; b < gt.size(); ++b) {
      const TimeNs dt = std::abs(est[a].t_ns - gt[b].t_ns);
      if (dt < max_dt_ns) candidates.emplace_back(dt, a, b);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> est_free(est.size(), true);
  std::vector<bool> gt_free(gt.size(), true);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& [dt, a, b] : candidates) {
    if (!est_free[a] || !gt_free[b]) continue;
    est_free[a] = false;
    gt_free[b] = false;
    pairs.emplace_back(a, b);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

Se3 gtPose(double t) {
  const Eigen::Vector3d p(3.0 * std::cos(0.3 * t), 3.0 * std::sin(0.3 * t), 0.2 * std::sin(t));
  return Se3(so3::expQuat(Eigen::Vector3d(0.05 * std::sin(t), 0.0, 0.3 * t + kPi / 2)), p);
}

void expectSameStatistics(const Statistics& a, const Statistics& b, const char* what) {
  EXPECT_EQ(a.rmse, b.rmse) << what;
  EXPECT_EQ(a.mean, b.mean) << what;
  EXPECT_EQ(a.median, b.median) << what;
  EXPECT_EQ(a.std, b.std) << what;
  EXPECT_EQ(a.min, b.min) << what;
  EXPECT_EQ(a.max, b.max) << what;
}

TEST(RepeatedStamps, EvaluatedLikeTheRpgToolsAssociation) {
  // Ground truth at 100 Hz for 30 s, with a 70 ms hole around t = 15 s (one pose left in it).
  const TimeNs t0 = 1'000'000'000'000;
  std::vector<StampedPose> gt;
  for (int i = 0; i <= 3000; ++i) {
    if (i >= 1497 && i <= 1503 && i != 1500) continue;
    gt.push_back({t0 + i * 10 * kMs, gtPose(0.01 * i)});
  }
  // Estimate at 10 Hz, 1 ms after the ground truth, with a small drift and a wobble; some stamps
  // get a second (or third) pose, 0.3 m off, as a relocalized SLAM system writes them.
  const std::vector<int> repeated{30, 31, 80, 150, 150, 220};
  std::vector<StampedPose> est;
  for (int k = 0; k < 300; ++k) {
    const double t = 0.1 * k;
    Se3 T = gtPose(t);
    const Eigen::Vector3d wobble(0.01 * std::sin(7.0 * k), 0.002 * k, 0.01 * std::cos(5.0 * k));
    T = Se3(T.quaternion(), T.translation() + wobble);
    const TimeNs t_ns = t0 + k * 100 * kMs + 1 * kMs;
    est.push_back({t_ns, T});
    for (const int r : repeated) {
      if (r == k)
        est.push_back({t_ns, Se3(T.quaternion(), T.translation() + Eigen::Vector3d(0.3, 0, 0))});
    }
  }
  const std::string path = (walkvio::testing::makeTempDir("repeated_stamps") / "est.tum").string();
  io::writeTumTrajectory(path, est);
  const std::vector<StampedPose> est_read = io::readEstimateTrajectory(path);
  ASSERT_EQ(est_read.size(), est.size());  // every repeated stamp is kept

  const EvalOptions options;
  const auto pairs = bruteForcePairs(est_read, gt, options.association.max_dt_ns);
  // The rule: the first pose of a stamp takes the closest ground truth (1 ms), a repeat the next
  // closest free one (9 ms); in the hole at 15 s the repeats find none and stay unmatched.
  EXPECT_EQ(pairs.size(), est_read.size() - 2);
  std::vector<StampedPose> paired;  // the rule's pairs, stamped exactly at their ground truth
  for (const auto& [a, b] : pairs) paired.push_back({gt[b].t_ns, est_read[a].T_world_body});
  for (std::size_t i = 1; i < paired.size(); ++i) ASSERT_LT(paired[i - 1].t_ns, paired[i].t_ns);

  const EvalResult with_repeats = evaluate(gt, est_read, options);
  const EvalResult reference = evaluate(gt, paired, options);
  EXPECT_EQ(with_repeats.n_matched, pairs.size());
  EXPECT_EQ(with_repeats.t_matched_ns, reference.t_matched_ns);
  EXPECT_EQ(with_repeats.gt_length_m, reference.gt_length_m);
  EXPECT_EQ(with_repeats.alignment.scale, reference.alignment.scale);
  EXPECT_EQ(with_repeats.alignment.R_gt_est, reference.alignment.R_gt_est);
  EXPECT_EQ(with_repeats.alignment.t_gt_est, reference.alignment.t_gt_est);
  expectSameStatistics(with_repeats.ate_trans_m, reference.ate_trans_m, "ATE trans");
  expectSameStatistics(with_repeats.ate_rot_deg, reference.ate_rot_deg, "ATE rot");
  ASSERT_EQ(with_repeats.relative.size(), reference.relative.size());
  for (std::size_t i = 0; i < reference.relative.size(); ++i) {
    expectSameStatistics(with_repeats.relative[i].trans_m, reference.relative[i].trans_m, "RE m");
    expectSameStatistics(with_repeats.relative[i].trans_perc, reference.relative[i].trans_perc,
                         "RE %");
    expectSameStatistics(with_repeats.relative[i].yaw_deg, reference.relative[i].yaw_deg, "RE yaw");
    expectSameStatistics(with_repeats.relative[i].rot_deg, reference.relative[i].rot_deg, "RE rot");
  }
  // The relocalized poses are in the figures: without them the ATE is smaller.
  std::vector<StampedPose> without;
  for (std::size_t i = 0; i < est_read.size(); ++i) {
    if (i == 0 || est_read[i].t_ns != est_read[i - 1].t_ns) without.push_back(est_read[i]);
  }
  EXPECT_LT(evaluate(gt, without, options).ate_trans_m.rmse, with_repeats.ate_trans_m.rmse);
}

}  // namespace
}  // namespace walkvio::eval
