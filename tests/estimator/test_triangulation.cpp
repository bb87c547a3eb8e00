#include <gtest/gtest.h>

#include <random>

#include "random_states.hpp"
#include "walkvio/estimator/feature_manager.hpp"

namespace walkvio::estimator {
namespace {

/// n cameras on a 1 m arc looking at the origin region; their views of p_world.
void makeViews(testing::RandomStates& rs, const Eigen::Vector3d& p_world, int n,
               std::vector<Se3>& T_world_cam, std::vector<Eigen::Vector3d>& x) {
  for (int k = 0; k < n; ++k) {
    const Se3 T(rs.rotation(0.2), Eigen::Vector3d(rs.uniform(-0.5, 0.5), rs.uniform(-0.5, 0.5), -5.0));
    T_world_cam.push_back(T);
    const Eigen::Vector3d p_cam = T.inverse() * p_world;
    x.push_back(p_cam / p_cam.z());
  }
}

TEST(Triangulation, RecoversThePointFromAnyNumberOfViews) {
  testing::RandomStates rs(11);
  for (const int n : {2, 3, 6, 12}) {
    const Eigen::Vector3d p = rs.vector(0.5);
    std::vector<Se3> T;
    std::vector<Eigen::Vector3d> x;
    makeViews(rs, p, n, T, x);
    const auto estimate = triangulateViews(T, x);
    ASSERT_TRUE(estimate.has_value()) << n << " views";
    EXPECT_LT((*estimate - p).norm(), 1e-9) << n << " views";
  }
}

TEST(Triangulation, MoreViewsAverageTheNoise) {
  // 0.5 px noise at f = 400 px: the error over 200 trials shrinks with the number of views.
  testing::RandomStates rs(12);
  std::mt19937_64 rng(12);
  std::normal_distribution<double> noise(0.0, 0.5 / 400.0);
  double err2 = 0.0, err10 = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d p = rs.vector(0.5);
    std::vector<Se3> T;
    std::vector<Eigen::Vector3d> x;
    makeViews(rs, p, 10, T, x);
    for (auto& xi : x) xi += Eigen::Vector3d(noise(rng), noise(rng), 0.0);
    const auto two = triangulateViews({T[0], T[1]}, {x[0], x[1]});
    const auto all = triangulateViews(T, x);
    ASSERT_TRUE(two && all);
    err2 += (*two - p).norm();
    err10 += (*all - p).norm();
  }
  EXPECT_LT(err10, 0.6 * err2);
}

TEST(Triangulation, RejectsTooFewViews) {
  EXPECT_FALSE(triangulateViews({Se3()}, {Eigen::Vector3d(0, 0, 1)}).has_value());
  EXPECT_FALSE(triangulateViews({}, {}).has_value());
}

}  // namespace
}  // namespace walkvio::estimator
