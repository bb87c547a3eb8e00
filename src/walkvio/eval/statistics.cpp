#include "walkvio/eval/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace walkvio::eval {

Statistics computeStatistics(const std::vector<double>& values) {
  Statistics s;
  s.num_samples = values.size();
  if (values.empty()) return s;
  const double n = static_cast<double>(values.size());
  double sum = 0.0;
  double sum_sq = 0.0;
  for (const double v : values) {
    sum += v;
    sum_sq += v * v;
  }
  s.mean = sum / n;
  s.rmse = std::sqrt(sum_sq / n);
  double sum_centered_sq = 0.0;
  for (const double v : values) sum_centered_sq += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(sum_centered_sq / n);
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  const std::size_t mid = sorted.size() / 2;
  s.median = sorted.size() % 2 == 1 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
  return s;
}

}  // namespace walkvio::eval
