#pragma once
// Summary statistics of an error sequence, as the rpg trajectory evaluation tool reports them:
// rmse = sqrt(sum e^2 / n), population std (ddof = 0), median of the sorted values (mean of the two
// middle ones for even n).

#include <cstddef>
#include <vector>

namespace walkvio::eval {

struct Statistics {
  double rmse = 0.0;
  double mean = 0.0;
  double median = 0.0;
  double std = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::size_t num_samples = 0;
};

/// All zero with num_samples = 0 for an empty input.
Statistics computeStatistics(const std::vector<double>& values);

}  // namespace walkvio::eval
