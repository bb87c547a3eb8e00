#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walkvio/core/so3.hpp"

namespace walkvio {
namespace {

Eigen::Vector3d randomRotationVector(std::mt19937_64& rng, double max_angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Vector3d axis(u(rng), u(rng), u(rng));
  axis.normalize();
  return axis * (max_angle * 0.5 * (u(rng) + 1.0));
}

TEST(So3, ExpLogRoundTrip) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d phi = randomRotationVector(rng, 3.1);
    EXPECT_LT((so3::log(so3::expQuat(phi)) - phi).norm(), 1e-12);
    EXPECT_LT((so3::log(so3::exp(phi)) - phi).norm(), 1e-9);
  }
  const Eigen::Vector3d tiny(1e-12, -2e-12, 3e-12);
  EXPECT_LT((so3::log(so3::expQuat(tiny)) - tiny).norm(), 1e-24);
}

TEST(So3, ExpMatchesAngleAxis) {
  const Eigen::Vector3d phi(0.3, -0.2, 0.5);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix();
  EXPECT_LT((so3::exp(phi) - R).norm(), 1e-14);
}

TEST(So3, RightJacobianMatchesFiniteDifference) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d phi = randomRotationVector(rng, 2.5);
    const Eigen::Matrix3d Jr = so3::rightJacobian(phi);
    Eigen::Matrix3d Jr_num;
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = Eigen::Vector3d::Unit(k) * h;
      // Log(Exp(phi)^T Exp(phi + d)) / h -> J_r column k.
      Jr_num.col(k) = (so3::log(so3::exp(phi).transpose() * so3::exp(phi + d)) -
                       so3::log(so3::exp(phi).transpose() * so3::exp(phi - d))) /
                      (2.0 * h);
    }
    EXPECT_LT((Jr - Jr_num).norm(), 1e-8);
    EXPECT_LT((so3::rightJacobianInverse(phi) * Jr - Eigen::Matrix3d::Identity()).norm(), 1e-10);
  }
}

TEST(So3, YawAndAngle) {
  EXPECT_NEAR(so3::yaw(so3::rotZ(0.7)), 0.7, 1e-15);
  EXPECT_NEAR(so3::angleFromTrace(so3::exp(Eigen::Vector3d(0.0, 0.4, 0.0))), 0.4, 1e-12);
  EXPECT_NEAR(so3::angleFromTrace(Eigen::Matrix3d::Identity()), 0.0, 0.0);
}

}  // namespace
}  // namespace walkvio
