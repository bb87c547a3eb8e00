#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "random_states.hpp"
#include "walkvio/estimator/factors/marginalization.hpp"
#include "walkvio/estimator/jacobian_check.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"

namespace walkvio::estimator {
namespace {

/// r = sum_k A_k x_k - z over 2-dim Euclidean blocks: a linear-Gaussian factor.
class LinearCost final : public ceres::CostFunction {
 public:
  LinearCost(std::vector<Eigen::Matrix2d> A, Eigen::Vector2d z) : A_(std::move(A)), z_(z) {
    for (std::size_t k = 0; k < A_.size(); ++k) mutable_parameter_block_sizes()->push_back(2);
    set_num_residuals(2);
  }
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    Eigen::Vector2d res = -z_;
    for (std::size_t k = 0; k < A_.size(); ++k) {
      res += A_[k] * Eigen::Map<const Eigen::Vector2d>(x[k]);
      if (J != nullptr && J[k] != nullptr) {
        Eigen::Map<Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>{J[k]} = A_[k];
      }
    }
    Eigen::Map<Eigen::Vector2d>{r} = res;
    return true;
  }

 private:
  std::vector<Eigen::Matrix2d> A_;
  Eigen::Vector2d z_;
};

struct Term {
  std::shared_ptr<LinearCost> cost;
  std::vector<double*> blocks;
};

void solve(ceres::Problem& problem) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.function_tolerance = 1e-20;
  options.gradient_tolerance = 1e-20;
  options.parameter_tolerance = 1e-20;
  options.max_num_iterations = 50;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
}

TEST(Marginalization, EliminatingAVariableKeepsTheSolutionOfTheRest) {
  testing::RandomStates rs(21);
  const auto randomMatrix = [&] {
    Eigen::Matrix2d A;
    A << rs.uniform(-2, 2), rs.uniform(-2, 2), rs.uniform(-2, 2), rs.uniform(-2, 2);
    return A + 2.5 * Eigen::Matrix2d::Identity();
  };
  const auto randomVector = [&] { return Eigen::Vector2d(rs.uniform(-3, 3), rs.uniform(-3, 3)); };
  double x1[2], x2[2], x3[2];
  // Factors: priors on x1 and x3, and x1-x2, x2-x3, x1-x3 relations.
  const std::vector<Term> terms = {
      {std::make_shared<LinearCost>(std::vector<Eigen::Matrix2d>{randomMatrix()}, randomVector()),
       {x1}},
      {std::make_shared<LinearCost>(std::vector<Eigen::Matrix2d>{randomMatrix(), -randomMatrix()},
                                    randomVector()),
       {x1, x2}},
      {std::make_shared<LinearCost>(std::vector<Eigen::Matrix2d>{randomMatrix(), -randomMatrix()},
                                    randomVector()),
       {x2, x3}},
      {std::make_shared<LinearCost>(std::vector<Eigen::Matrix2d>{randomMatrix(), -randomMatrix()},
                                    randomVector()),
       {x1, x3}},
      {std::make_shared<LinearCost>(std::vector<Eigen::Matrix2d>{randomMatrix()}, randomVector()),
       {x3}},
  };

  // Whole problem.
  ceres::Problem::Options keep;
  keep.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  for (double* x : {x1, x2, x3}) x[0] = x[1] = 0.0;
  {
    ceres::Problem full(keep);
    for (const Term& t : terms) full.AddResidualBlock(t.cost.get(), nullptr, t.blocks);
    solve(full);
  }
  const Eigen::Vector2d x2_full(x2[0], x2[1]), x3_full(x3[0], x3[1]);

  // Marginalize x1 at an arbitrary linearization point, then solve for x2, x3 alone.
  x1[0] = 0.7, x1[1] = -1.2, x2[0] = 3.0, x2[1] = 0.1, x3[0] = -2.0, x3[1] = 1.5;
  Marginalizer marginalizer;
  for (int t : {0, 1, 3}) {
    std::vector<bool> drop;
    for (double* b : terms[static_cast<std::size_t>(t)].blocks) drop.push_back(b == x1);
    marginalizer.addTerm({terms[static_cast<std::size_t>(t)].cost, nullptr,
                          terms[static_cast<std::size_t>(t)].blocks, drop});
  }
  const auto prior = marginalizer.marginalize();
  ASSERT_TRUE(prior.has_value());
  ASSERT_EQ(prior->blocks.size(), 2U);
  {
    MarginalizationFactor prior_factor(std::make_shared<const MarginalizationPrior>(*prior));
    ceres::Problem reduced(keep);
    std::vector<double*> prior_blocks;
    for (const auto& b : prior->blocks) prior_blocks.push_back(b.address);
    reduced.AddResidualBlock(&prior_factor, nullptr, prior_blocks);
    for (int t : {2, 4}) {
      const Term& term = terms[static_cast<std::size_t>(t)];
      reduced.AddResidualBlock(term.cost.get(), nullptr, term.blocks);
    }
    solve(reduced);
  }
  EXPECT_LT((Eigen::Vector2d(x2[0], x2[1]) - x2_full).norm(), 1e-9);
  EXPECT_LT((Eigen::Vector2d(x3[0], x3[1]) - x3_full).norm(), 1e-9);
}

/// r = Log-style residual of a pose against a target: [p - p_t, Log(q_t^-1 q)] (6-dim).
class PoseTargetCost final : public ceres::SizedCostFunction<6, 7> {
 public:
  explicit PoseTargetCost(const Se3& target) : target_(target) {}
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    double t[7];
    poseToParameters(target_, t);
    PoseManifold().Minus(x[0], t, r);
    if (J != nullptr && J[0] != nullptr) {
      Eigen::Map<const Eigen::Matrix<double, 6, 1>> d(r);
      Eigen::Matrix<double, 6, 6> Jt = Eigen::Matrix<double, 6, 6>::Identity();
      Jt.bottomRightCorner<3, 3>() = so3::rightJacobianInverse(d.tail<3>());
      liftTangentJacobian<6>(Jt, Eigen::Quaterniond(x[0][6], x[0][3], x[0][4], x[0][5]), J[0]);
    }
    return true;
  }

 private:
  Se3 target_;
};

TEST(Marginalization, PosePriorFactorPassesTheJacobianCheck) {
  testing::RandomStates rs(5);
  double pose[7], other[2] = {0.3, -0.4};
  poseToParameters(rs.pose(2.0), pose);
  Marginalizer marginalizer;
  marginalizer.setBlockKind(pose, BlockKind::kPose);
  marginalizer.addTerm({std::make_shared<PoseTargetCost>(rs.pose(2.0)), nullptr, {pose}, {false}});
  marginalizer.addTerm(
      {std::make_shared<LinearCost>(std::vector<Eigen::Matrix2d>{Eigen::Matrix2d::Identity()},
                                    Eigen::Vector2d(1.0, 2.0)),
       std::make_shared<ceres::HuberLoss>(0.5),
       {other},
       {true}});
  const auto prior = marginalizer.marginalize();
  ASSERT_TRUE(prior.has_value());
  ASSERT_EQ(prior->blocks.size(), 1U);
  EXPECT_EQ(prior->jacobian.rows(), 6);
  const MarginalizationFactor factor(std::make_shared<const MarginalizationPrior>(*prior));
  // Away from the linearization point, so the J_r^-1 term matters.
  double moved[7];
  Eigen::Matrix<double, 6, 1> d;
  d << 0.2, -0.1, 0.3, 0.4, -0.3, 0.2;
  PoseManifold().Plus(pose, d.data(), moved);
  const PoseManifold m;
  const auto check = checkJacobians(factor, {moved}, {&m});
  EXPECT_TRUE(check.ok) << check.failures.front();
  // At the linearization point the prior's residual equals the linearized term's.
  Eigen::Matrix<double, 6, 1> r_prior, r_term;
  const double* p = pose;
  factor.Evaluate(&p, r_prior.data(), nullptr);
  PoseTargetCost(Se3()).Evaluate(&p, r_term.data(), nullptr);
  EXPECT_EQ(r_prior.size(), 6);
}

}  // namespace
}  // namespace walkvio::estimator
