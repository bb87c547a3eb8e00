// odometry::FramePrefetcher: frames come back in order, the worker stays at most `depth` ahead, a
// loader exception reaches the consumer at the frame it failed on, and destruction mid-run
// neither hangs nor loads on.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "walkvio/odometry/frame_prefetcher.hpp"

namespace walkvio::odometry {
namespace {

/// Polls until `done` or 5 s passed (a loaded machine may be slow to schedule the worker).
template <typename Predicate>
bool eventually(Predicate done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

FramePrefetcher::Frame frameOf(std::size_t k) {
  return {cv::Mat(2, 2, CV_8UC1, cv::Scalar(static_cast<double>(k % 256))), cv::Mat()};
}

TEST(FramePrefetcher, ReturnsEveryFrameInOrder) {
  FramePrefetcher prefetcher(frameOf, 3, 40, 4);
  for (std::size_t k = 3; k < 40; ++k) {
    const FramePrefetcher::Frame f = prefetcher.next();
    ASSERT_FALSE(f.first.empty());
    EXPECT_EQ(f.first.at<std::uint8_t>(0, 0), k % 256) << "frame " << k;
  }
  EXPECT_THROW(prefetcher.next(), std::out_of_range);
}

TEST(FramePrefetcher, StaysAtMostDepthAhead) {
  std::atomic<std::size_t> loaded{0};
  FramePrefetcher prefetcher(
      [&](std::size_t k) {
        ++loaded;
        return frameOf(k);
      },
      0, 100, 3);
  // Nothing consumed: the worker fills its 3 slots and waits (it never gets further).
  ASSERT_TRUE(eventually([&] { return loaded.load() >= 3; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(loaded.load(), 3U);
  prefetcher.next();
  ASSERT_TRUE(eventually([&] { return loaded.load() >= 4; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(loaded.load(), 4U);
}

TEST(FramePrefetcher, RethrowsTheLoadersErrorAtItsFrame) {
  FramePrefetcher prefetcher(
      [](std::size_t k) {
        if (k == 5) throw std::runtime_error("frame 5: cannot read");
        return frameOf(k);
      },
      0, 10, 2);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(prefetcher.next().first.at<std::uint8_t>(0, 0), k);
  EXPECT_THROW(prefetcher.next(), std::runtime_error);
  EXPECT_THROW(prefetcher.next(), std::runtime_error);  // it stays failed
}

TEST(FramePrefetcher, DestructionWhileAheadStopsTheWorker) {
  std::atomic<std::size_t> loaded{0};
  {
    FramePrefetcher prefetcher(
        [&](std::size_t k) {
          ++loaded;
          return frameOf(k);
        },
        0, 1000, 2);
    prefetcher.next();
  }  // must return: the worker waits for room and is told to stop
  const std::size_t at_destruction = loaded.load();
  EXPECT_LE(at_destruction, 4U);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(loaded.load(), at_destruction);
}

}  // namespace
}  // namespace walkvio::odometry
