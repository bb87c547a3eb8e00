#include "walkvio/estimator/jacobian_check.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace walkvio::estimator {

namespace {
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
}  // namespace

JacobianCheckResult checkJacobians(const ceres::CostFunction& cost,
                                   const std::vector<double*>& parameters,
                                   const std::vector<const ceres::Manifold*>& manifolds,
                                   const JacobianCheckOptions& options) {
  JacobianCheckResult result;
  const int rows = cost.num_residuals();
  const auto& sizes = cost.parameter_block_sizes();
  const auto fail = [&](const std::string& what) {
    result.ok = false;
    result.failures.push_back(what);
  };

  Eigen::VectorXd r0(rows);
  std::vector<RowMajorMatrix> J(sizes.size());
  std::vector<double*> J_ptrs;
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    J[b].resize(rows, sizes[b]);
    J_ptrs.push_back(J[b].data());
  }
  if (!cost.Evaluate(parameters.data(), r0.data(), J_ptrs.data())) {
    fail("evaluation failed at the given parameters");
    return result;
  }

  for (std::size_t b = 0; b < sizes.size(); ++b) {
    const ceres::Manifold* manifold = manifolds[b];
    const int ambient = sizes[b];
    const int tangent = manifold != nullptr ? manifold->TangentSize() : ambient;
    RowMajorMatrix J_analytic = J[b];
    if (manifold != nullptr) {
      RowMajorMatrix plus(ambient, tangent);
      manifold->PlusJacobian(parameters[b], plus.data());
      J_analytic = J[b] * plus;
    }
    const std::vector<double> x(parameters[b], parameters[b] + ambient);
    std::vector<double> x_shifted(ambient);
    std::vector<double*> shifted = parameters;
    shifted[b] = x_shifted.data();
    for (int k = 0; k < tangent; ++k) {
      Eigen::VectorXd r_plus(rows), r_minus(rows);
      for (const double sign : {1.0, -1.0}) {
        Eigen::VectorXd delta = Eigen::VectorXd::Zero(tangent);
        delta(k) = sign * options.step;
        if (manifold != nullptr) {
          manifold->Plus(x.data(), delta.data(), x_shifted.data());
        } else {
          for (int i = 0; i < ambient; ++i) x_shifted[i] = x[i] + delta(i);
        }
        Eigen::VectorXd& r_out = sign > 0 ? r_plus : r_minus;
        if (!cost.Evaluate(shifted.data(), r_out.data(), nullptr)) {
          fail("evaluation failed when perturbing block " + std::to_string(b));
          return result;
        }
      }
      const Eigen::VectorXd numeric = (r_plus - r_minus) / (2.0 * options.step);
      for (int i = 0; i < rows; ++i) {
        const double a = J_analytic(i, k);
        const double n = numeric(i);
        const double err = std::abs(a - n);
        result.max_abs_error = std::max(result.max_abs_error, err);
        if (err > options.absolute_tolerance &&
            err > options.relative_tolerance * std::max(std::abs(a), std::abs(n))) {
          std::ostringstream what;
          what << "block " << b << ", residual " << i << ", tangent " << k << ": analytic " << a
               << " numeric " << n;
          fail(what.str());
        }
      }
    }
  }
  return result;
}

}  // namespace walkvio::estimator
