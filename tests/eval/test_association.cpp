#include <gtest/gtest.h>

#include "walkvio/core/errors.hpp"
#include "walkvio/eval/association.hpp"

namespace walkvio::eval {
namespace {

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;
constexpr TimeNs kMs = 1'000'000;

TEST(Associate, ClosestPairsFirstAndOneToOne) {
  // Estimate 1 (t = 10 ms) is closest to gt 0 (t = 9 ms, dt 1 ms), so estimate 0 (t = 5 ms,
  // dt 4 ms to gt 0) must fall back to nothing else within range.
  const std::vector<TimeNs> est{5 * kMs, 10 * kMs};
  const std::vector<TimeNs> gt{9 * kMs, 40 * kMs};
  EXPECT_EQ(associate(est, gt), (Pairs{{1, 0}}));
}

TEST(Associate, BoundIsStrict) {
  const std::vector<TimeNs> est{0, 100 * kMs};
  const std::vector<TimeNs> gt{20 * kMs, 100 * kMs + 19 * kMs};
  // |0 - 20 ms| = 20 ms is not < 20 ms; 19 ms is.
  EXPECT_EQ(associate(est, gt), (Pairs{{1, 1}}));
}

TEST(Associate, TiesGoToTheLowerIndices) {
  const std::vector<TimeNs> est{10 * kMs};
  const std::vector<TimeNs> gt{5 * kMs, 15 * kMs};
  EXPECT_EQ(associate(est, gt), (Pairs{{0, 0}}));
}

TEST(Associate, OffsetShiftsTheGroundTruth) {
  const std::vector<TimeNs> est{1000 * kMs, 1100 * kMs};
  const std::vector<TimeNs> gt{500 * kMs, 600 * kMs};
  EXPECT_TRUE(associate(est, gt).empty());
  AssociationOptions options;
  options.offset_ns = 500 * kMs;
  EXPECT_EQ(associate(est, gt, options), (Pairs{{0, 0}, {1, 1}}));
}

TEST(Associate, EmptyInputsAndUnsortedInput) {
  EXPECT_TRUE(associate({}, {1, 2, 3}).empty());
  EXPECT_TRUE(associate({1, 2, 3}, {}).empty());
  EXPECT_THROW(associate({3, 1}, {1, 2}), InvalidArgument);
}

TEST(Associate, DenseStreamsMatchEveryEstimate) {
  std::vector<TimeNs> gt, est;
  for (int i = 0; i < 1000; ++i) gt.push_back(i * 5 * kMs);             // 200 Hz
  for (int i = 0; i < 100; ++i) est.push_back(i * 50 * kMs + 1 * kMs);  // 20 Hz, 1 ms late
  const Pairs m = associate(est, gt);
  ASSERT_EQ(m.size(), 100U);
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i], std::make_pair(i, 10 * i));
}

}  // namespace
}  // namespace walkvio::eval
