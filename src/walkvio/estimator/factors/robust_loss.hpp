#pragma once
// Robust losses of the factors, and the leg loss under a weight.
//
// A leg factor returns the weighted residual Gamma-scaled L r (leg_factor.hpp), and Ceres applies
// the loss to its squared norm. With the loss's scale a multiplied by the weight's RMS gain
// g = |Gamma|_F / sqrt(3), an isotropic Gamma = g I gives exactly
//   rho_{a g}(g^2 s) = g^2 rho_a(s),  s = |L r|^2      (Huber and Cauchy alike)
// so the weight scales the cost, and the outlier decision is taken on the unweighted whitened
// residual. (With a fixed a, a weight of 10 put every inlier deep in the Cauchy tail, where the
// loss undid the weight.)

#include <ceres/loss_function.h>

#include <Eigen/Core>
#include <memory>

#include "walkvio/estimator/estimator_options.hpp"

namespace walkvio::estimator {

/// The loss of kind `loss` with scale a; null for RobustLoss::kNone.
std::unique_ptr<ceres::LossFunction> makeRobustLoss(RobustLoss loss, double scale);

/// g = |Gamma|_F / sqrt(3): 1 for the identity, w for w I.
double weightGain(const Eigen::Matrix3d& gamma);

}  // namespace walkvio::estimator
