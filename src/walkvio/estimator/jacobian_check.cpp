#include "walkvio/estimator/jacobian_check.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace walkvio::estimator {

namespace {
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The tangent Jacobian of block b: J_ambient times the manifold's plus Jacobian.
RowMajorMatrix tangentJacobian(const RowMajorMatrix& J_ambient, const ceres::Manifold* manifold,
                               const double* x) {
  if (manifold == nullptr) return J_ambient;
  RowMajorMatrix plus(J_ambient.cols(), manifold->TangentSize());
  manifold->PlusJacobian(x, plus.data());
  return J_ambient * plus;
}

/// Central difference (r(x [+] h e_k) - r(x [+] -h e_k)) / 2h of block b's tangent coordinate k;
/// false when the cost cannot be evaluated.
bool numericColumn(const ceres::CostFunction& cost, const std::vector<double*>& parameters,
                   std::size_t b, const ceres::Manifold* manifold, int k, double step,
                   Eigen::VectorXd* numeric) {
  const int rows = cost.num_residuals();
  const int ambient = cost.parameter_block_sizes()[b];
  const int tangent = manifold != nullptr ? manifold->TangentSize() : ambient;
  const std::vector<double> x(parameters[b], parameters[b] + ambient);
  std::vector<double> x_shifted(static_cast<std::size_t>(ambient));
  std::vector<double*> shifted = parameters;
  shifted[b] = x_shifted.data();
  Eigen::VectorXd r_plus(rows), r_minus(rows);
  for (const double sign : {1.0, -1.0}) {
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(tangent);
    delta(k) = sign * step;
    if (manifold != nullptr) {
      manifold->Plus(x.data(), delta.data(), x_shifted.data());
    } else {
      for (int i = 0; i < ambient; ++i) x_shifted[i] = x[i] + delta(i);
    }
    Eigen::VectorXd& r_out = sign > 0 ? r_plus : r_minus;
    if (!cost.Evaluate(shifted.data(), r_out.data(), nullptr)) return false;
  }
  *numeric = (r_plus - r_minus) / (2.0 * step);
  return true;
}

/// Compares column k of the analytic tangent Jacobian with the numeric one.
void compareColumn(const RowMajorMatrix& J_analytic, const Eigen::VectorXd& numeric,
                   std::size_t b, int k, const JacobianCheckOptions& options,
                   JacobianCheckResult& result) {
  for (int i = 0; i < static_cast<int>(numeric.size()); ++i) {
    const double a = J_analytic(i, k);
    const double n = numeric(i);
    const double err = std::abs(a - n);
    result.max_abs_error = std::max(result.max_abs_error, err);
    if (err > options.absolute_tolerance &&
        err > options.relative_tolerance * std::max(std::abs(a), std::abs(n))) {
      std::ostringstream what;
      what << "block " << b << ", residual " << i << ", tangent " << k << ": analytic " << a
           << " numeric " << n;
      result.ok = false;
      result.failures.push_back(what.str());
    }
  }
}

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
    const int tangent = manifold != nullptr ? manifold->TangentSize() : sizes[b];
    const RowMajorMatrix J_analytic = tangentJacobian(J[b], manifold, parameters[b]);
    for (int k = 0; k < tangent; ++k) {
      Eigen::VectorXd numeric;
      if (!numericColumn(cost, parameters, b, manifold, k, options.step, &numeric)) {
        fail("evaluation failed when perturbing block " + std::to_string(b));
        return result;
      }
      compareColumn(J_analytic, numeric, b, k, options, result);
    }
  }
  return result;
}

}  // namespace walkvio::estimator
