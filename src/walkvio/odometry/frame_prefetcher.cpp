#include "walkvio/odometry/frame_prefetcher.hpp"

#include <algorithm>
#include <stdexcept>

namespace walkvio::odometry {

FramePrefetcher::FramePrefetcher(std::function<Frame(std::size_t)> load, std::size_t first,
                                 std::size_t end, std::size_t depth)
    : load_(std::move(load)),
      next_to_load_(first),
      next_to_return_(first),
      end_(end),
      depth_(std::max<std::size_t>(1, depth)) {
  worker_ = std::thread([this] { run(); });
}

FramePrefetcher::~FramePrefetcher() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  taken_.notify_all();
  worker_.join();
}

void FramePrefetcher::run() {
  for (;;) {
    std::size_t k = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      taken_.wait(lock, [this] { return stop_ || ready_.size() < depth_; });
      if (stop_ || next_to_load_ >= end_ || error_ != nullptr) return;
      k = next_to_load_;
    }
    try {
      Frame frame = load_(k);
      const std::lock_guard<std::mutex> lock(mutex_);
      ready_.push_back(std::move(frame));
      ++next_to_load_;
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
    }
    loaded_.notify_one();
  }
}

FramePrefetcher::Frame FramePrefetcher::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (next_to_return_ >= end_) throw std::out_of_range("FramePrefetcher: past the last frame");
  loaded_.wait(lock, [this] { return !ready_.empty() || error_ != nullptr; });
  if (ready_.empty()) std::rethrow_exception(error_);
  Frame frame = std::move(ready_.front());
  ready_.pop_front();
  ++next_to_return_;
  lock.unlock();
  taken_.notify_one();
  return frame;
}

}  // namespace walkvio::odometry
