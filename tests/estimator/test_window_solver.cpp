#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "random_states.hpp"
#include "walkvio/estimator/factors/leg_factor.hpp"
#include "walkvio/estimator/factors/reprojection_factor.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"
#include "walkvio/estimator/window_solver.hpp"

namespace walkvio::estimator {
namespace {

/// r = A (x - z) on a 9-dim Euclidean block (a stand-in for the speed-bias priors).
class PriorCost9 final : public ceres::SizedCostFunction<9, 9> {
 public:
  PriorCost9(Eigen::Matrix<double, 9, 9> A, Eigen::Matrix<double, 9, 1> z) : A_(A), z_(z) {}
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    Eigen::Map<Eigen::Matrix<double, 9, 1>>{r} =
        A_ * (Eigen::Map<const Eigen::Matrix<double, 9, 1>>(x[0]) - z_);
    if (J != nullptr && J[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 9, 9, Eigen::RowMajor>>{J[0]} = A_;
    }
    return true;
  }

 private:
  Eigen::Matrix<double, 9, 9> A_;
  Eigen::Matrix<double, 9, 1> z_;
};

/// Fails to evaluate where its scalar block exceeds `limit` (a reprojection behind the camera).
class FailsAbove final : public ceres::SizedCostFunction<1, 1> {
 public:
  FailsAbove(double target, double limit) : target_(target), limit_(limit) {}
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    if (x[0][0] > limit_) return false;
    r[0] = 10.0 * (x[0][0] - target_);
    if (J != nullptr && J[0] != nullptr) J[0][0] = 10.0;
    return true;
  }

 private:
  double target_, limit_;
};

/// r = x0 - x1 on two scalars.
class Difference final : public ceres::SizedCostFunction<1, 1, 1> {
 public:
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    r[0] = x[0][0] - x[1][0];
    if (J != nullptr && J[0] != nullptr) J[0][0] = 1.0;
    if (J != nullptr && J[1] != nullptr) J[1][0] = -1.0;
    return true;
  }
};

constexpr int kPoses = 5;
constexpr int kLandmarks = 40;

/// A small window: poses (the first held constant, the gauge), 9-dim blocks with priors, inverse
/// depths seen by every later pose (mono reprojection, half of them under a Huber loss), and
/// leg-like relative factors under a Cauchy loss. Built twice from one seed: identical values.
struct TestWindow {
  std::array<std::array<double, 7>, kPoses> pose{};
  std::array<std::array<double, 9>, kPoses> extra{};
  std::array<double, 7> T_body_cam{};
  std::array<double, 1> td{{0.0}};
  std::array<std::array<double, 1>, kLandmarks> lambda{};
  PoseManifold manifold;
  ceres::HuberLoss huber{1.0};
  ceres::CauchyLoss cauchy{1.0};
  WindowSolver solver;
  std::vector<WindowSolver::ResidualId> legs;

  explicit TestWindow(std::uint64_t seed, double perturbation = 1.0) {
    testing::RandomStates rs(seed);
    std::vector<Se3> truth;
    for (int k = 0; k < kPoses; ++k) {
      truth.emplace_back(rs.rotation(0.05),
                         Eigen::Vector3d(0.3 * k, 0.05 * k, 0.0) + rs.vector(0.02));
      Se3 start(truth.back().quaternion() * so3::expQuat(rs.vector(0.01 * perturbation)),
                truth.back().translation() + rs.vector(0.03 * perturbation));
      if (k == 0) start = truth.back();
      poseToParameters(start, pose[static_cast<std::size_t>(k)].data());
      solver.addStateBlock(pose[static_cast<std::size_t>(k)].data(), 7, &manifold);
      solver.addStateBlock(extra[static_cast<std::size_t>(k)].data(), 9);
    }
    solver.setBlockConstant(pose[0].data());
    poseToParameters(Se3(), T_body_cam.data());
    solver.addStateBlock(T_body_cam.data(), 7, &manifold);
    solver.setBlockConstant(T_body_cam.data());
    solver.addStateBlock(td.data(), 1);
    solver.setBlockConstant(td.data());

    for (int k = 0; k < kPoses; ++k) {
      Eigen::Matrix<double, 9, 9> A = Eigen::Matrix<double, 9, 9>::Identity() * 5.0;
      A(0, 1) = rs.uniform(-1.0, 1.0);
      Eigen::Matrix<double, 9, 1> z;
      for (int i = 0; i < 9; ++i) z[i] = rs.uniform(-1.0, 1.0);
      // One outlier prior, so that the Cauchy loss is in its down-weighting range.
      if (k == 2) z *= 10.0;
      solver.addResidual(std::make_unique<PriorCost9>(A, z), k == 2 ? &cauchy : nullptr,
                         {extra[static_cast<std::size_t>(k)].data()});
    }
    for (int l = 0; l < kLandmarks; ++l) {
      const Eigen::Vector3d p_w(rs.uniform(-2.0, 2.0), rs.uniform(-2.0, 2.0), rs.uniform(3.0, 8.0));
      const int anchor = l % 2;
      const Eigen::Vector3d p_a = truth[static_cast<std::size_t>(anchor)].inverse() * p_w;
      const double depth = p_a.z() * (1.0 + 0.1 * perturbation * rs.uniform(-1.0, 1.0));
      lambda[static_cast<std::size_t>(l)][0] = 1.0 / depth;
      solver.addLandmarkBlock(lambda[static_cast<std::size_t>(l)].data());
      for (int j = anchor + 1; j < kPoses; ++j) {
        const Eigen::Vector3d p_j = truth[static_cast<std::size_t>(j)].inverse() * p_w;
        FeatureObservationPair obs;
        obs.x_i = p_a / p_a.z();
        obs.x_j = p_j / p_j.z();
        obs.x_j.head<2>() += 2e-3 * Eigen::Vector2d(rs.uniform(-1.0, 1.0), rs.uniform(-1.0, 1.0));
        obs.sqrt_information = 200.0 * Eigen::Matrix2d::Identity();
        solver.addResidual(std::make_unique<ReprojectionTwoFrameOneCamFactor>(obs),
                           l % 4 == 0 ? &huber : nullptr,
                           {pose[static_cast<std::size_t>(anchor)].data(),
                            pose[static_cast<std::size_t>(j)].data(), T_body_cam.data(),
                            lambda[static_cast<std::size_t>(l)].data(), td.data()});
      }
    }
    for (int j = 1; j < kPoses; ++j) {
      LegFootPair pair;
      const Eigen::Vector3d foot_w(0.3 * j, 0.2, -0.5);
      pair.s_i_body = truth[static_cast<std::size_t>(j - 1)].inverse() * foot_w;
      pair.s_j_body = truth[static_cast<std::size_t>(j)].inverse() * foot_w + rs.vector(0.01);
      pair.weight = 30.0 * Eigen::Matrix3d::Identity();
      legs.push_back(solver.addResidual(std::make_unique<LegFactor>(pair), &cauchy,
                                        {pose[static_cast<std::size_t>(j - 1)].data(),
                                         pose[static_cast<std::size_t>(j)].data()}));
    }
  }

  std::vector<double> values() const {
    std::vector<double> v;
    for (const auto& p : pose) v.insert(v.end(), p.begin(), p.end());
    for (const auto& e : extra) v.insert(v.end(), e.begin(), e.end());
    for (const auto& l : lambda) v.push_back(l[0]);
    return v;
  }
};

WindowSolverOptions options(WindowSolverBackend backend, int iterations, double radius = 1e4) {
  WindowSolverOptions o;
  o.backend = backend;
  o.max_num_iterations = iterations;
  o.max_solver_time_s = 100.0;
  o.function_tolerance = 1e-12;
  o.initial_trust_region_radius = radius;
  return o;
}

void expectSameValues(const TestWindow& a, const TestWindow& b, double tol) {
  const std::vector<double> va = a.values(), vb = b.values();
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t i = 0; i < va.size(); ++i) EXPECT_NEAR(va[i], vb[i], tol) << "value " << i;
}

TEST(WindowSolver, TakesTheSameStepsAsCeresDogleg) {
  // Same start, same trust region rules: after every number of iterations the two backends hold
  // the same state, with the same accepted steps.
  for (const int iterations : {1, 2, 3, 5}) {
    TestWindow own(7), reference(7);
    const WindowSolverSummary s_own =
        own.solver.solve(options(WindowSolverBackend::kOwn, iterations));
    const WindowSolverSummary s_ceres =
        reference.solver.solve(options(WindowSolverBackend::kCeres, iterations));
    ASSERT_TRUE(s_own.usable);
    ASSERT_TRUE(s_ceres.usable);
    EXPECT_EQ(s_own.accepted_steps, s_ceres.accepted_steps) << iterations << " iterations";
    EXPECT_NEAR(s_own.initial_cost, s_ceres.initial_cost, 1e-9 * s_ceres.initial_cost);
    EXPECT_NEAR(s_own.final_cost, s_ceres.final_cost, 1e-7 * s_ceres.final_cost);
    EXPECT_LT(s_own.final_cost, 0.5 * s_own.initial_cost);
    expectSameValues(own, reference, 1e-8);
  }
}

TEST(WindowSolver, SmallTrustRegionTakesTheDoglegPathAsCeres) {
  // A radius far below the Gauss-Newton step: the first steps are the gradient and the
  // interpolated dogleg segments, and the radius then grows on good steps.
  for (const double radius : {1e-3, 3e-2, 0.3}) {
    TestWindow own(11), reference(11);
    const auto s_own = own.solver.solve(options(WindowSolverBackend::kOwn, 4, radius));
    const auto s_ceres = reference.solver.solve(options(WindowSolverBackend::kCeres, 4, radius));
    EXPECT_EQ(s_own.accepted_steps, s_ceres.accepted_steps) << "radius " << radius;
    EXPECT_LT(s_own.final_cost, s_own.initial_cost);
    expectSameValues(own, reference, 1e-8);
  }
}

TEST(WindowSolver, ConvergesToTheMinimumCeresFinds) {
  TestWindow own(3, 3.0), reference(3, 3.0);
  const auto s_own = own.solver.solve(options(WindowSolverBackend::kOwn, 50));
  const auto s_ceres = reference.solver.solve(options(WindowSolverBackend::kCeres, 50));
  EXPECT_NEAR(s_own.final_cost, s_ceres.final_cost, 1e-9 * s_ceres.final_cost);
  expectSameValues(own, reference, 1e-7);
  // At the minimum no step lowers the cost any more.
  double cost = 0.0;
  ASSERT_TRUE(own.solver.totalCost(&cost));
  EXPECT_NEAR(cost, s_own.final_cost, 1e-12 * cost);
}

TEST(WindowSolver, ResidualCostsAndRemoval) {
  TestWindow w(5);
  double total = 0.0, leg = 0.0;
  ASSERT_TRUE(w.solver.totalCost(&total));
  ASSERT_TRUE(w.solver.residualCost(w.legs[1], &leg));
  EXPECT_GT(leg, 0.0);
  w.solver.removeResidual(w.legs[1]);
  double after = 0.0;
  ASSERT_TRUE(w.solver.totalCost(&after));
  EXPECT_NEAR(after, total - leg, 1e-12 * total);
}

TEST(WindowSolver, AStepThatCannotBeEvaluatedIsRejectedAndAStartThatCannotIsNotUsable) {
  {
    // The minimum (target 2) lies beyond the region where the cost is defined (x <= 1.5): the
    // full step fails, is rejected, and the halved trust region keeps the solver inside. (The
    // radius of 10, in the scaled variables, lets the first step reach x = 1.)
    std::array<double, 1> x{{0.0}};
    WindowSolver solver;
    solver.addStateBlock(x.data(), 1);
    solver.addResidual(std::make_unique<FailsAbove>(2.0, 1.5), nullptr, {x.data()});
    const auto s = solver.solve(options(WindowSolverBackend::kOwn, 6, 10.0));
    EXPECT_TRUE(s.usable);
    EXPECT_GT(s.tried_steps, s.accepted_steps);
    EXPECT_GE(s.accepted_steps, 1);
    EXPECT_GT(x[0], 0.5);
    EXPECT_LE(x[0], 1.5);
  }
  {
    std::array<double, 1> x{{3.0}};
    WindowSolver solver;
    solver.addStateBlock(x.data(), 1);
    solver.addResidual(std::make_unique<FailsAbove>(2.0, 1.5), nullptr, {x.data()});
    const auto s = solver.solve(options(WindowSolverBackend::kOwn, 6));
    EXPECT_FALSE(s.usable);
    EXPECT_EQ(x[0], 3.0);
  }
}

TEST(WindowSolver, RejectsMalformedProblems) {
  std::array<double, 1> a{{0.0}}, b{{0.0}}, unknown{{0.0}};
  std::array<double, 9> e{};
  WindowSolver solver;
  solver.addLandmarkBlock(a.data());
  solver.addLandmarkBlock(b.data());
  solver.addStateBlock(e.data(), 9);
  EXPECT_THROW(
      solver.addResidual(std::make_unique<FailsAbove>(0.0, 1.0), nullptr, {unknown.data()}),
      std::invalid_argument);
  EXPECT_THROW(solver.addResidual(std::make_unique<FailsAbove>(0.0, 1.0), nullptr, {e.data()}),
               std::invalid_argument);
  EXPECT_THROW(solver.addResidual(std::make_unique<Difference>(), nullptr, {a.data(), b.data()}),
               std::invalid_argument);
  EXPECT_THROW(solver.setBounds(e.data(), 9, 0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace walkvio::estimator
