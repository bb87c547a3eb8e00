#include <gtest/gtest.h>

#include "random_states.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"

namespace walkvio::estimator {
namespace {

TEST(PoseManifold, PlusMinusRoundTripAndJacobians) {
  testing::RandomStates rs(1);
  const PoseManifold manifold;
  for (int trial = 0; trial < 50; ++trial) {
    double x[7], y[7];
    poseToParameters(rs.pose(5.0), x);
    Eigen::Matrix<double, 6, 1> d;
    d << rs.vector(1.0), rs.vector(0.5);
    manifold.Plus(x, d.data(), y);
    Eigen::Matrix<double, 6, 1> back;
    manifold.Minus(y, x, back.data());
    EXPECT_LT((back - d).norm(), 1e-12);

    Eigen::Matrix<double, 7, 6, Eigen::RowMajor> plus;
    Eigen::Matrix<double, 6, 7, Eigen::RowMajor> minus;
    manifold.PlusJacobian(x, plus.data());
    manifold.MinusJacobian(x, minus.data());
    EXPECT_LT((minus * plus - Eigen::Matrix<double, 6, 6>::Identity()).norm(), 1e-12);
    // PlusJacobian equals central differences of Plus.
    const double h = 1e-6;
    for (int k = 0; k < 6; ++k) {
      double xp[7], xm[7];
      Eigen::Matrix<double, 6, 1> e = Eigen::Matrix<double, 6, 1>::Zero();
      e(k) = h;
      manifold.Plus(x, e.data(), xp);
      e(k) = -h;
      manifold.Plus(x, e.data(), xm);
      for (int i = 0; i < 7; ++i) EXPECT_NEAR((xp[i] - xm[i]) / (2 * h), plus(i, k), 1e-8);
    }
  }
}

}  // namespace
}  // namespace walkvio::estimator
