#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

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

/// Well-conditioned random 2x2 factors and measurements of the linear tests.
struct RandomLinear {
  explicit RandomLinear(std::uint64_t seed) : rs(seed) {}
  // Returns a Matrix2d, not `auto`: an expression would refer to the function's local A (the
  // sanitizer build caught exactly that: a stack use after return).
  Eigen::Matrix2d matrix() {
    Eigen::Matrix2d A;
    A << rs.uniform(-2, 2), rs.uniform(-2, 2), rs.uniform(-2, 2), rs.uniform(-2, 2);
    return A + 2.5 * Eigen::Matrix2d::Identity();
  }
  Eigen::Vector2d vector() { return Eigen::Vector2d(rs.uniform(-3, 3), rs.uniform(-3, 3)); }
  testing::RandomStates rs;
};

TEST(Marginalization, EliminatingAVariableKeepsTheSolutionOfTheRest) {
  RandomLinear random(21);
  const auto randomMatrix = [&] { return random.matrix(); };
  const auto randomVector = [&] { return random.vector(); };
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

TEST(Marginalization, ConstantBlocksStayOutOfThePriorAndKeepTheSolution) {
  RandomLinear random(23);
  const auto randomMatrix = [&] { return random.matrix(); };
  const auto randomVector = [&] { return random.vector(); };
  double x1[2], x2[2], x3[2] = {0.4, -0.9};  // x3: held constant (an extrinsic not estimated)
  const std::vector<Term> terms = {
      {std::make_shared<LinearCost>(std::vector<Eigen::Matrix2d>{randomMatrix()}, randomVector()),
       {x1}},
      {std::make_shared<LinearCost>(
           std::vector<Eigen::Matrix2d>{randomMatrix(), -randomMatrix(), randomMatrix()},
           randomVector()),
       {x1, x2, x3}},
      {std::make_shared<LinearCost>(std::vector<Eigen::Matrix2d>{randomMatrix(), -randomMatrix()},
                                    randomVector()),
       {x2, x3}},
  };
  ceres::Problem::Options keep;
  keep.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  x1[0] = x1[1] = x2[0] = x2[1] = 0.0;
  {
    ceres::Problem full(keep);
    for (const Term& t : terms) full.AddResidualBlock(t.cost.get(), nullptr, t.blocks);
    full.SetParameterBlockConstant(x3);
    solve(full);
  }
  const Eigen::Vector2d x2_full(x2[0], x2[1]);

  x1[0] = -0.3, x1[1] = 0.8, x2[0] = 1.0, x2[1] = 2.0;
  Marginalizer marginalizer;
  marginalizer.setBlockConstant(x3);
  marginalizer.addTerm({terms[0].cost, nullptr, terms[0].blocks, {true}});
  marginalizer.addTerm({terms[1].cost, nullptr, terms[1].blocks, {true, false, false}});
  const auto prior = marginalizer.marginalize();
  ASSERT_TRUE(prior.has_value());
  ASSERT_EQ(prior->blocks.size(), 1U) << "the constant block must not be in the prior";
  EXPECT_EQ(prior->blocks[0].address, x2);
  EXPECT_EQ(prior->jacobian.cols(), 2);
  {
    MarginalizationFactor prior_factor(std::make_shared<const MarginalizationPrior>(*prior));
    ceres::Problem reduced(keep);
    reduced.AddResidualBlock(&prior_factor, nullptr, std::vector<double*>{x2});
    reduced.AddResidualBlock(terms[2].cost.get(), nullptr, terms[2].blocks);
    reduced.SetParameterBlockConstant(x3);
    solve(reduced);
  }
  EXPECT_LT((Eigen::Vector2d(x2[0], x2[1]) - x2_full).norm(), 1e-9);
}

/// r = sum_k A_k x_k - z over Euclidean blocks of any size (rows fixed).
class DenseLinearCost final : public ceres::CostFunction {
 public:
  DenseLinearCost(std::vector<Eigen::MatrixXd> A, Eigen::VectorXd z) : A_(std::move(A)), z_(std::move(z)) {
    for (const auto& a : A_) mutable_parameter_block_sizes()->push_back(static_cast<int>(a.cols()));
    set_num_residuals(static_cast<int>(z_.size()));
  }
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    Eigen::VectorXd res = -z_;
    for (std::size_t k = 0; k < A_.size(); ++k) {
      res += A_[k] * Eigen::Map<const Eigen::VectorXd>(x[k], A_[k].cols());
      if (J != nullptr && J[k] != nullptr) {
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            J[k], A_[k].rows(), A_[k].cols()) = A_[k];
      }
    }
    Eigen::Map<Eigen::VectorXd>(r, res.size()) = res;
    return true;
  }

 private:
  std::vector<Eigen::MatrixXd> A_;
  Eigen::VectorXd z_;
};

TEST(Marginalization, LandmarkEliminationEqualsTheDenseSchurComplement) {
  // The shape of a VIO window's marginalization: a dropped frame state (6-dim) with 30 scalar
  // landmarks anchored in it, each seen from some of 4 kept frame states (3-dim), and a gauge:
  // no factor fixes the kept frames' common translation, so H* is singular along it.
  testing::RandomStates rs(5);
  std::vector<std::vector<double>> storage;
  const auto block = [&](int size) {
    storage.emplace_back(static_cast<std::size_t>(size));
    for (double& v : storage.back()) v = rs.uniform(-1, 1);
    return storage.back().data();
  };
  storage.reserve(64);
  double* dropped_frame = block(6);
  std::vector<double*> kept;
  for (int f = 0; f < 4; ++f) kept.push_back(block(3));
  std::vector<double*> landmarks;
  for (int l = 0; l < 30; ++l) landmarks.push_back(block(1));
  const auto random = [&](int rows, int cols) {
    Eigen::MatrixXd A(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) A(i, j) = rs.uniform(-2, 2);
    return A;
  };
  struct DenseTerm {
    std::shared_ptr<DenseLinearCost> cost;
    std::vector<double*> blocks;
  };
  std::vector<DenseTerm> terms;
  for (int l = 0; l < 30; ++l) {
    for (int f = 0; f < 4; ++f) {
      if ((l + f) % 3 == 0) continue;
      // A relative observation: the kept frame enters as +B, a translation gauge (B's columns are
      // the same for all frames, so adding a common offset to all kept frames changes nothing).
      const Eigen::MatrixXd B = random(2, 3);
      terms.push_back({std::make_shared<DenseLinearCost>(
                           std::vector<Eigen::MatrixXd>{random(2, 6), random(2, 1), B, -B},
                           random(2, 1)),
                       {dropped_frame, landmarks[static_cast<std::size_t>(l)],
                        kept[static_cast<std::size_t>(f)], kept[static_cast<std::size_t>((f + 1) % 4)]}});
    }
  }
  terms.push_back({std::make_shared<DenseLinearCost>(std::vector<Eigen::MatrixXd>{random(6, 6)},
                                                     random(6, 1)),
                   {dropped_frame}});
  Marginalizer marginalizer;
  for (const DenseTerm& t : terms) {
    std::vector<bool> drop;
    for (double* b : t.blocks) {
      drop.push_back(b == dropped_frame ||
                     std::find(landmarks.begin(), landmarks.end(), b) != landmarks.end());
    }
    marginalizer.addTerm({t.cost, nullptr, t.blocks, drop});
  }
  const auto prior = marginalizer.marginalize();
  ASSERT_TRUE(prior.has_value());
  ASSERT_EQ(prior->blocks.size(), 4U);

  // Reference: dense normal equations over [frame | landmarks | kept in the prior's order].
  std::vector<double*> order{dropped_frame};
  order.insert(order.end(), landmarks.begin(), landmarks.end());
  std::map<const double*, std::pair<int, int>> where;  // offset, size
  int n = 0;
  for (double* b : order) where[b] = {n, b == dropped_frame ? 6 : 1}, n += where[b].second;
  const int m = n;
  for (const auto& pb : prior->blocks) where[pb.address] = {n, 3}, n += 3;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  for (const DenseTerm& t : terms) {
    std::vector<Eigen::MatrixXd> J;
    Eigen::VectorXd r(t.cost->num_residuals());
    std::vector<double*> ptrs;
    for (std::size_t b = 0; b < t.blocks.size(); ++b) {
      J.emplace_back(Eigen::MatrixXd(t.cost->num_residuals(), t.cost->parameter_block_sizes()[b]));
    }
    std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Jr;
    for (const auto& j : J) Jr.emplace_back(j.rows(), j.cols());
    for (auto& j : Jr) ptrs.push_back(j.data());
    ASSERT_TRUE(t.cost->Evaluate(t.blocks.data(), r.data(), ptrs.data()));
    for (std::size_t a = 0; a < t.blocks.size(); ++a) {
      const auto [oa, sa] = where[t.blocks[a]];
      g.segment(oa, sa) += Jr[a].transpose() * r;
      for (std::size_t c = 0; c < t.blocks.size(); ++c) {
        const auto [oc, sc] = where[t.blocks[c]];
        H.block(oa, oc, sa, sc) += Jr[a].transpose() * Jr[c];
      }
    }
  }
  const int k = n - m;
  const Eigen::MatrixXd Hmm_inv = H.topLeftCorner(m, m).inverse();
  const Eigen::MatrixXd H_star =
      H.bottomRightCorner(k, k) - H.bottomLeftCorner(k, m) * Hmm_inv * H.topRightCorner(m, k);
  const Eigen::VectorXd b_star = g.tail(k) - H.bottomLeftCorner(k, m) * Hmm_inv * g.head(m);

  const Eigen::MatrixXd JtJ = prior->jacobian.transpose() * prior->jacobian;
  const Eigen::VectorXd Jtr = prior->jacobian.transpose() * prior->residual;
  EXPECT_LT((JtJ - H_star).norm(), 1e-8 * H_star.norm());
  EXPECT_LT((Jtr - b_star).norm(), 1e-8 * b_star.norm());
  // The gauge is kept: H* has a 3-dim null space, and so has the prior.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(JtJ);
  EXPECT_LT(es.eigenvalues().head(3).cwiseAbs().maxCoeff(), 1e-8 * es.eigenvalues().maxCoeff());
  EXPECT_GT(es.eigenvalues()(3), 1e-3 * es.eigenvalues().maxCoeff());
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
