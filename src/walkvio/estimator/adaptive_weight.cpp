#include "walkvio/estimator/adaptive_weight.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>

namespace walkvio::estimator {

std::string toString(GammaForm form) {
  switch (form) {
    case GammaForm::kPaper:
      return "paper";
    case GammaForm::kPrincipal:
      return "principal";
    case GammaForm::kIsotropic:
      break;
  }
  return "isotropic";
}

std::optional<GammaForm> gammaFormFromString(const std::string& name) {
  for (const GammaForm f : {GammaForm::kPaper, GammaForm::kPrincipal, GammaForm::kIsotropic}) {
    if (name == toString(f)) return f;
  }
  return std::nullopt;
}

namespace {

/// Reorders eigenpairs so that column k of P is the eigenvector closest to body axis k (largest
/// |P_kk| over the 6 permutations), with P_kk >= 0.
void pairWithBodyAxes(Eigen::Matrix3d& P, Eigen::Vector3d& lambda) {
  std::array<int, 3> perm{0, 1, 2}, best = perm;
  double best_score = -1.0;
  do {
    double score = 0.0;
    for (int k = 0; k < 3; ++k) score += std::abs(P(k, perm[static_cast<std::size_t>(k)]));
    if (score > best_score) {
      best_score = score;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  Eigen::Matrix3d P_sorted;
  Eigen::Vector3d lambda_sorted;
  for (int k = 0; k < 3; ++k) {
    const int c = best[static_cast<std::size_t>(k)];
    P_sorted.col(k) = P(k, c) < 0.0 ? Eigen::Vector3d(-P.col(c)) : Eigen::Vector3d(P.col(c));
    lambda_sorted(k) = lambda(c);
  }
  P = P_sorted;
  lambda = lambda_sorted;
}

}  // namespace

AdaptiveWeight computeAdaptiveWeight(const std::vector<Eigen::Vector2d>& d_px,
                                     const Eigen::Matrix3d& R_body_cam,
                                     const AdaptiveWeightOptions& options) {
  AdaptiveWeight out;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  int n = 0;
  for (const Eigen::Vector2d& d : d_px) {
    if (!d.allFinite()) continue;
    mean += d;
    ++n;
  }
  if (n < std::max(2, options.min_frames) || !(options.lambda_ref_px2 > 0.0)) return out;
  mean /= n;
  Eigen::Matrix2d C_img = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& d : d_px) {
    if (!d.allFinite()) continue;
    C_img += (d - mean) * (d - mean).transpose();
  }
  Eigen::Matrix<double, 3, 2> A;
  A << R_body_cam.col(0), R_body_cam.col(1);
  const Eigen::Vector3d a_z = R_body_cam.col(2);
  out.C_body = options.lambda_ref_px2 * a_z * a_z.transpose() + A * C_img * A.transpose();

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(out.C_body);
  Eigen::Matrix3d P = eig.eigenvectors();
  Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(0.0);
  pairWithBodyAxes(P, lambda);
  const double lo = options.gamma_min * options.gamma_min;
  const double hi = options.gamma_max * options.gamma_max;
  for (int k = 0; k < 3; ++k) {
    out.lambda_scaled(k) = std::clamp(lambda(k) / options.lambda_ref_px2, lo, hi);
  }
  out.P = P;
  const Eigen::Matrix3d sqrt_lambda = out.lambda_scaled.cwiseSqrt().asDiagonal();
  switch (options.form) {
    case GammaForm::kPaper:
      out.gamma = P * sqrt_lambda;
      break;
    case GammaForm::kPrincipal:
      out.gamma = sqrt_lambda * P.transpose();
      break;
    case GammaForm::kIsotropic:
      out.gamma = std::sqrt(out.lambda_scaled.maxCoeff()) * Eigen::Matrix3d::Identity();
      break;
  }
  return out;
}

}  // namespace walkvio::estimator
