#pragma once
// Bezier curves in 3D with derivatives: B(u) = sum_i C(n,i) u^i (1-u)^(n-i) P_i, u in [0, 1].
// Derivatives use the hodograph: B'(u) = n sum_i b_{i,n-1}(u) (P_{i+1} - P_i), and likewise B''.

#include <Eigen/Core>
#include <array>
#include <cstddef>

namespace walkvio::sim {

struct BezierPoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d dp_du = Eigen::Vector3d::Zero();
  Eigen::Vector3d d2p_du2 = Eigen::Vector3d::Zero();
};

namespace detail {
/// De Casteljau evaluation of the first m points of `pts` (a curve of degree m - 1).
template <std::size_t N>
Eigen::Vector3d deCasteljau(std::array<Eigen::Vector3d, N> pts, std::size_t m, double u) {
  for (std::size_t level = 1; level < m; ++level) {
    for (std::size_t i = 0; i + level < m; ++i) pts[i] = (1.0 - u) * pts[i] + u * pts[i + 1];
  }
  return pts[0];
}
}  // namespace detail

/// Value and first two derivatives (with respect to u) of the Bezier curve with control points P.
template <std::size_t N>
BezierPoint evaluateBezier(const std::array<Eigen::Vector3d, N>& P, double u) {
  static_assert(N >= 3, "need at least a quadratic curve");
  const double n = static_cast<double>(N - 1);
  std::array<Eigen::Vector3d, N> d1{}, d2{};
  for (std::size_t i = 0; i + 1 < N; ++i) d1[i] = n * (P[i + 1] - P[i]);
  for (std::size_t i = 0; i + 2 < N; ++i) d2[i] = (n - 1.0) * (d1[i + 1] - d1[i]);
  BezierPoint out;
  out.p = detail::deCasteljau(P, N, u);
  out.dp_du = detail::deCasteljau(d1, N - 1, u);
  out.d2p_du2 = detail::deCasteljau(d2, N - 2, u);
  return out;
}

}  // namespace walkvio::sim
