#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walkvio/estimator/adaptive_weight.hpp"

namespace walkvio::estimator {
namespace {

/// A forward-looking camera: optical axis = body x, image x = -body y, image y = -body z.
Eigen::Matrix3d forwardCamera() {
  Eigen::Matrix3d R_body_cam;
  R_body_cam.col(0) = -Eigen::Vector3d::UnitY();
  R_body_cam.col(1) = -Eigen::Vector3d::UnitZ();
  R_body_cam.col(2) = Eigen::Vector3d::UnitX();
  return R_body_cam;
}

std::vector<Eigen::Vector2d> motions(std::uint64_t seed, int n, double sx, double sy, double rho) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Vector2d> d;
  for (int k = 0; k < n; ++k) {
    const double a = normal(rng), b = normal(rng);
    d.emplace_back(3.0 + sx * a, -1.0 + sy * (rho * a + std::sqrt(1 - rho * rho) * b));
  }
  return d;
}

TEST(AdaptiveWeight, BodyCovarianceIsThePapersMatrixForAForwardCamera) {
  AdaptiveWeightOptions o;
  o.lambda_ref_px2 = 1.0;  // the paper's unscaled C
  const auto d = motions(1, 11, 2.0, 1.0, 0.5);
  const AdaptiveWeight w = computeAdaptiveWeight(d, forwardCamera(), o);
  double mx = 0, my = 0;
  for (const auto& v : d) {
    mx += v.x() / 11;
    my += v.y() / 11;
  }
  double cxx = 0, cxy = 0, cyy = 0;
  for (const auto& v : d) {
    cxx += (v.x() - mx) * (v.x() - mx);
    cxy += (v.x() - mx) * (v.y() - my);
    cyy += (v.y() - my) * (v.y() - my);
  }
  Eigen::Matrix3d expected;
  expected << 1, 0, 0, 0, cxx, cxy, 0, cxy, cyy;  // image x, y -> body -y, -z: signs cancel
  EXPECT_LT((w.C_body - expected).norm(), 1e-12);
}

TEST(AdaptiveWeight, GammaReproducesTheEigenDecomposition) {
  AdaptiveWeightOptions o;
  o.lambda_ref_px2 = 4.0;
  o.gamma_min = 1e-3;
  o.gamma_max = 1e3;  // no clamping
  o.form = GammaForm::kPaper;
  const AdaptiveWeight w = computeAdaptiveWeight(motions(2, 11, 2.0, 1.0, 0.6), forwardCamera(), o);
  // P orthonormal, C = P (lambda_ref Lambda_s) P^T.
  EXPECT_LT((w.P.transpose() * w.P - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  const Eigen::Matrix3d C = w.P * (o.lambda_ref_px2 * w.lambda_scaled).asDiagonal() * w.P.transpose();
  EXPECT_LT((C - w.C_body).norm(), 1e-9);
  // Paper form: Gamma^T Gamma = Lambda_s (the weights act on the residual's own axes).
  EXPECT_LT((w.gamma.transpose() * w.gamma - Eigen::Matrix3d(w.lambda_scaled.asDiagonal())).norm(),
            1e-12);
  // The optical axis (body x) keeps weight 1 and is paired with the x residual.
  EXPECT_NEAR(w.lambda_scaled.x(), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(w.P(0, 0)), 1.0, 1e-12);

  o.form = GammaForm::kPrincipal;
  const AdaptiveWeight p = computeAdaptiveWeight(motions(2, 11, 2.0, 1.0, 0.6), forwardCamera(), o);
  // Principal form: Gamma^T Gamma = C / lambda_ref.
  EXPECT_LT((p.gamma.transpose() * p.gamma - p.C_body / o.lambda_ref_px2).norm(), 1e-9);

  o.form = GammaForm::kIsotropic;
  const AdaptiveWeight i = computeAdaptiveWeight(motions(2, 11, 2.0, 1.0, 0.6), forwardCamera(), o);
  // Isotropic form: every axis gets the largest scaled eigenvalue's root.
  EXPECT_GT(i.lambda_scaled.maxCoeff(), 1.5);
  EXPECT_LT((i.gamma - std::sqrt(i.lambda_scaled.maxCoeff()) * Eigen::Matrix3d::Identity()).norm(),
            1e-12);
  EXPECT_LT((i.lambda_scaled - p.lambda_scaled).norm(), 1e-9);
}

TEST(AdaptiveWeight, LargerWalkingMotionGivesLargerWeights) {
  AdaptiveWeightOptions o;
  o.gamma_min = 0.01;  // no clamping: compare the raw scaled eigenvalues
  o.gamma_max = 100.0;
  const AdaptiveWeight small = computeAdaptiveWeight(motions(3, 11, 0.5, 0.5, 0.0), forwardCamera(), o);
  const AdaptiveWeight large = computeAdaptiveWeight(motions(3, 11, 3.0, 3.0, 0.0), forwardCamera(), o);
  EXPECT_GT(large.lambda_scaled.tail<2>().minCoeff(), 4.0 * small.lambda_scaled.tail<2>().maxCoeff());
  // With a clamp [1, gamma_max] and a reference above the small motion's variance: small motion
  // keeps the fixed weight, large raises it.
  AdaptiveWeightOptions d;
  d.lambda_ref_px2 = 20.0;
  d.gamma_min = 1.0;
  d.gamma_max = 4.0;
  const AdaptiveWeight small_d = computeAdaptiveWeight(motions(3, 11, 0.5, 0.5, 0.0), forwardCamera(), d);
  const AdaptiveWeight large_d = computeAdaptiveWeight(motions(3, 11, 3.0, 3.0, 0.0), forwardCamera(), d);
  EXPECT_EQ(small_d.lambda_scaled, Eigen::Vector3d::Ones());
  EXPECT_GT(large_d.lambda_scaled.tail<2>().maxCoeff(), 4.0);
}

TEST(AdaptiveWeight, ClampsAndFallsBackToIdentity) {
  AdaptiveWeightOptions o;
  o.gamma_min = 0.5;
  o.gamma_max = 2.0;
  const AdaptiveWeight tiny = computeAdaptiveWeight(motions(4, 11, 1e-3, 1e-3, 0.0), forwardCamera(), o);
  EXPECT_NEAR(tiny.lambda_scaled.y(), 0.25, 1e-12);
  EXPECT_NEAR(tiny.lambda_scaled.z(), 0.25, 1e-12);
  const AdaptiveWeight huge = computeAdaptiveWeight(motions(4, 11, 1e3, 1e3, 0.0), forwardCamera(), o);
  EXPECT_NEAR(huge.lambda_scaled.y(), 4.0, 1e-12);
  // Too few usable frames (NaN = a frame without tracked features): identity.
  std::vector<Eigen::Vector2d> d = {Eigen::Vector2d(1, 2),
                                    Eigen::Vector2d::Constant(std::nan("")),
                                    Eigen::Vector2d(2, 1)};
  const AdaptiveWeight none = computeAdaptiveWeight(d, forwardCamera(), o);
  EXPECT_EQ(none.gamma, Eigen::Matrix3d::Identity());
  EXPECT_EQ(none.lambda_scaled, Eigen::Vector3d::Ones());
}

TEST(AdaptiveWeight, GammaFormNamesRoundTrip) {
  for (const GammaForm f : {GammaForm::kPaper, GammaForm::kPrincipal, GammaForm::kIsotropic}) {
    EXPECT_EQ(gammaFormFromString(toString(f)), f);
  }
  EXPECT_FALSE(gammaFormFromString("eigen").has_value());
}

}  // namespace
}  // namespace walkvio::estimator
