#pragma once
// Decode-ahead of a run's stereo frames: a worker thread calls load(k) for k = first, first + 1,
// ... < end, in order, at most `depth` frames ahead of the consumer, so PNG decoding overlaps
// the estimator (on a robot the camera driver delivers decoded images; offline it is PNG work the
// pipeline does not do). next() returns the frames in order; an exception thrown by load is
// rethrown by the next() that would have returned its frame. load is only ever called from the
// worker thread, one call at a time.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

#include <opencv2/core.hpp>

namespace walkvio::odometry {

class FramePrefetcher {
 public:
  using Frame = std::pair<cv::Mat, cv::Mat>;
  FramePrefetcher(std::function<Frame(std::size_t)> load, std::size_t first, std::size_t end,
                  std::size_t depth);
  /// Stops the worker (after the load it is in) and joins it.
  ~FramePrefetcher();
  FramePrefetcher(const FramePrefetcher&) = delete;
  FramePrefetcher& operator=(const FramePrefetcher&) = delete;

  /// The next frame in order; blocks until it is loaded. Throws what load threw, or
  /// std::out_of_range past `end`.
  Frame next();

 private:
  void run();

  std::function<Frame(std::size_t)> load_;
  std::size_t next_to_load_, next_to_return_, end_, depth_;
  std::mutex mutex_;
  std::condition_variable loaded_;  ///< consumer waits: a frame or an error
  std::condition_variable taken_;   ///< worker waits: room in the queue, or stop
  std::deque<Frame> ready_;
  std::exception_ptr error_;
  bool stop_ = false;
  std::thread worker_;
};

}  // namespace walkvio::odometry
