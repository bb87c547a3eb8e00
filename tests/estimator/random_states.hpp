#pragma once
// Seeded random states for factor tests.

#include <random>

#include "walkvio/core/math.hpp"
#include "walkvio/core/se3.hpp"
#include "walkvio/core/so3.hpp"

namespace walkvio::testing {

class RandomStates {
 public:
  explicit RandomStates(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  Eigen::Vector3d vector(double scale) {
    return Eigen::Vector3d(uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale));
  }
  Eigen::Quaterniond rotation(double max_angle = kPi) {
    Eigen::Vector3d axis = vector(1.0).normalized();
    return so3::expQuat(axis * uniform(0.0, max_angle));
  }
  Se3 pose(double translation_scale) { return Se3(rotation(), vector(translation_scale)); }

 private:
  std::mt19937_64 rng_;
};

}  // namespace walkvio::testing
