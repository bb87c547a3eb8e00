#pragma once
// Wall-clock interval timer (steady clock) for the per-stage timings of the stats output and the
// benchmarks.

#include <chrono>

namespace walkvio {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  /// Time since construction.
  double elapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }
  double elapsedS() const { return elapsedMs() / 1e3; }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace walkvio
