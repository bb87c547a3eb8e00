#pragma once
// Order statistics of test samples (error distributions of trackers and estimators).

#include <algorithm>
#include <cstddef>
#include <vector>

namespace walkvio::testing {

/// The element at rank floor(q (n - 1)) of v (q in [0, 1]); 0 for an empty v.
inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
  return v[i];
}

/// The element at rank n / 2 of v (the upper median for even n); 0 for an empty v.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace walkvio::testing
