#pragma once
// Checks a cost function's analytic Jacobians against central differences on each parameter
// block's manifold: for every tangent direction e_k of block b,
//   J_num(:, k) = (r(x_b [+] h e_k) - r(x_b [+] -h e_k)) / (2 h),
// compared with J_analytic_ambient(b) * PlusJacobian(x_b). Every factor is tested with it.

#include <ceres/cost_function.h>
#include <ceres/manifold.h>

#include <string>
#include <vector>

namespace walkvio::estimator {

struct JacobianCheckOptions {
  double step = 1e-6;
  double relative_tolerance = 1e-6;  ///< |a - n| <= rel * max(|a|, |n|) passes
  double absolute_tolerance = 1e-8;  ///< ... or |a - n| <= abs passes
};

struct JacobianCheckResult {
  bool ok = true;
  double max_abs_error = 0.0;
  std::vector<std::string> failures;  ///< "block b, residual i, tangent k: analytic a numeric n"
};

/// `manifolds[b]` null means Euclidean. Evaluation failure is reported as a failure.
JacobianCheckResult checkJacobians(const ceres::CostFunction& cost,
                                   const std::vector<double*>& parameters,
                                   const std::vector<const ceres::Manifold*>& manifolds,
                                   const JacobianCheckOptions& options = {});

}  // namespace walkvio::estimator
