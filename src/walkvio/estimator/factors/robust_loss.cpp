#include "walkvio/estimator/factors/robust_loss.hpp"

#include <cmath>

namespace walkvio::estimator {

std::unique_ptr<ceres::LossFunction> makeRobustLoss(RobustLoss loss, double scale) {
  switch (loss) {
    case RobustLoss::kHuber:
      return std::make_unique<ceres::HuberLoss>(scale);
    case RobustLoss::kCauchy:
      return std::make_unique<ceres::CauchyLoss>(scale);
    case RobustLoss::kNone:
      break;
  }
  return nullptr;
}

double weightGain(const Eigen::Matrix3d& gamma) { return gamma.norm() / std::sqrt(3.0); }

}  // namespace walkvio::estimator
