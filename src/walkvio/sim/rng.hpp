#pragma once
// Deterministic random numbers for the dataset generator and the world builder: identical bytes on
// every platform and standard library (std:: distributions are not, so none is used here).
//
//   nextU64: splitmix64 (Steele, Lea, Flood 2014): state += 0x9e3779b97f4a7c15, then the
//            mix x ^= x >> 30; x *= 0xbf58476d1ce4e5b9; x ^= x >> 27; x *= 0x94d049bb133111eb;
//            x ^= x >> 31.
//   uniform: the top 53 bits of nextU64 times 2^-53, in [0, 1) (exact in double).
//   normal:  Box-Muller, sqrt(-2 ln(1 - u1)) cos(2 pi u2); one normal per call (the sine half is
//            discarded so the stream position does not depend on a cached value).

#include <cmath>
#include <cstdint>
#include <string_view>

#include "walkvio/core/math.hpp"

namespace walkvio::sim {

/// The splitmix64 finalizer: a bijective 64-bit integer hash.
constexpr std::uint64_t splitmix64Mix(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

/// A seed for an independent stream named `stream_name` ("imu", "gait_timing", ...) of `seed`:
/// splitmix64Mix(seed ^ splitmix64Mix(FNV-1a-64(stream_name))).
inline std::uint64_t deriveSeed(std::uint64_t seed, std::string_view stream_name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a offset basis
  for (const char c : stream_name) {
    h ^= static_cast<std::uint64_t>(static_cast<unsigned char>(c));
    h *= 0x100000001b3ULL;  // FNV-1a prime
  }
  return splitmix64Mix(seed ^ splitmix64Mix(h));
}

/// A small deterministic generator (splitmix64). Copyable; each copy continues the same stream.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  std::uint64_t nextU64() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return splitmix64Mix(state_);
  }

  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(nextU64() >> 11) * 0x1.0p-53; }

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Integer in [lo, hi] (inclusive); the modulo bias is below 2^-32 for small ranges.
  int uniformInt(int lo, int hi) {
    const auto range = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo + 1);
    return lo + static_cast<int>(nextU64() % range);
  }

  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }

  /// Standard normal (Box-Muller).
  double normal() {
    const double u1 = uniform();
    const double u2 = uniform();
    constexpr double kTwoPi = 2.0 * kPi;
    return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(kTwoPi * u2);
  }

  /// An independent generator for a sub-task (seeded by the next draw), so adding draws in one
  /// place does not shift the others.
  Rng fork() { return Rng(nextU64()); }

 private:
  std::uint64_t state_;
};

}  // namespace walkvio::sim
