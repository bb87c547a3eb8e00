#pragma once
// Deterministic random numbers for world generation: splitmix64 (Steele, Lea, Flood 2014).
// Only integer arithmetic and one exact scaling, so every platform draws the same world from
// the same seed (std:: distributions are not portable between standard libraries).

#include <cstdint>

namespace walkvio::sim {

class WorldRng {
 public:
  explicit WorldRng(std::uint64_t seed) : state_(seed) {}

  /// Next raw 64-bit value.
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  /// Uniform in [0, 1) from the top 53 bits (exact in double).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Integer in [lo, hi] (inclusive); the modulo bias is below 2^-32 for small ranges.
  int uniformInt(int lo, int hi) {
    const auto range = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo + 1);
    return lo + static_cast<int>(next() % range);
  }

  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }

  /// An independent generator for a sub-task, so adding draws in one place does not shift others.
  WorldRng fork() { return WorldRng(next()); }

 private:
  std::uint64_t state_;
};

}  // namespace walkvio::sim
