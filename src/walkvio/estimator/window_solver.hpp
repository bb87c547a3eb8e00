#pragma once
// The sliding window's nonlinear least-squares solver: a dogleg trust-region method (Powell's
// dogleg with Jacobi scaling, as Ceres' TRADITIONAL_DOGLEG with DENSE_SCHUR) on a problem of two
// kinds of variables:
//   - state blocks (poses on their manifold, speeds and biases): the dense reduced system;
//   - landmark blocks (one inverse depth each): eliminated by the Schur complement.
// Each residual touches at most one landmark, so a landmark's elimination is the rank-one update
//   S -= w w^T / h_ll,   w = the landmark's column of J^T J over the state blocks it sees,
// done in fixed-size pieces. Ceres does the same work with generic dynamic-size blocks and a lock
// per cell; on the window this solver gives the same steps at about half the time
// (docs/speed.md).
//
// Residuals are ceres::CostFunction objects (ambient Jacobians, row-major) with an optional
// ceres::LossFunction, so the factors serve this solver, Ceres and the marginalization alike.
// Cost = 1/2 sum rho(|r|^2); the robust loss enters the Gauss-Newton model through the Triggs
// correction, as in Ceres.

#include <ceres/cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <unordered_map>
#include <vector>

#include "walkvio/estimator/solver_backend.hpp"

namespace walkvio::estimator {

struct WindowSolverOptions {
  WindowSolverBackend backend = WindowSolverBackend::kOwn;
  int max_num_iterations = 5;                ///< steps tried, accepted or not (Ceres' meaning)
  double max_solver_time_s = 0.04;           ///< no new step after this much wall time
  double function_tolerance = 1e-4;          ///< |cost change| <= this x cost: converged
  double initial_trust_region_radius = 1e4;  ///< in the Jacobi-scaled variables
};

struct WindowSolverSummary {
  bool usable = false;  ///< the start point could be evaluated (the state is then finite)
  int tried_steps = 0;
  int accepted_steps = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  double last_relative_cost_change = 0.0;  ///< (cost before - cost after) / cost of the last step
  int num_residual_blocks = 0;
  double evaluation_ms = 0.0;     ///< residuals and Jacobians
  double linear_solver_ms = 0.0;  ///< Schur complement, dense Cholesky, back substitution
  double total_ms = 0.0;
};

class WindowSolver {
 public:
  using ResidualId = std::size_t;

  /// A block of the dense reduced system; `manifold` null: Euclidean. Not owned.
  void addStateBlock(double* x, int ambient_size, const ceres::Manifold* manifold = nullptr);
  /// A scalar eliminated by the Schur complement. A residual may touch at most one.
  void addLandmarkBlock(double* x);
  void setBlockConstant(double* x);
  /// Box constraint on one coordinate of a Euclidean block; a problem with bounds is solved by
  /// Ceres whatever the backend option says.
  void setBounds(double* x, int index, double lower, double upper);

  /// Blocks must have been added. Throws std::invalid_argument on an unknown block, a size that
  /// does not match the cost function or a second landmark in one residual.
  ResidualId addResidual(std::unique_ptr<ceres::CostFunction> cost, const ceres::LossFunction* loss,
                         const std::vector<double*>& blocks);
  void removeResidual(ResidualId id);
  /// 1/2 rho(|r|^2) at the current values; false when the residual cannot be evaluated.
  bool residualCost(ResidualId id, double* cost) const;
  /// The whole cost at the current values; false when a residual cannot be evaluated.
  bool totalCost(double* cost) const;

  WindowSolverSummary solve(const WindowSolverOptions& options);

 private:
  struct Block {
    double* x = nullptr;
    int ambient = 0;
    int tangent = 0;
    const ceres::Manifold* manifold = nullptr;
    bool landmark = false;
    bool constant = false;
    int offset = -1;  ///< state: first row in the reduced system; landmark: its index
  };
  struct Residual {
    std::unique_ptr<ceres::CostFunction> cost;
    const ceres::LossFunction* loss = nullptr;
    std::vector<int> blocks;
    std::size_t first = 0;  ///< its parameter pointers start at block_data_[first]
    int landmark = -1;      ///< block index of the landmark it touches, or -1
    bool active = true;
  };
  /// One landmark's coupling with a state block: the rows of J_state^T j_landmark.
  struct Coupling {
    int offset = 0;
    int dim = 0;
    Eigen::Matrix<double, 9, 1> w;
  };
  struct Landmark {
    double h = 0.0;  ///< j^T j
    double g = 0.0;  ///< j^T r
    std::vector<Coupling> couplings;
  };

  struct Bound {
    double* x;
    int index;
    double lower;
    double upper;
  };
  /// A free state block's tangent Jacobian in one residual (m x dim, row-major).
  struct Piece {
    int offset;
    int dim;
    const double* J;
  };

  /// The dogleg's scaled-space quantities of the current linearization.
  struct DoglegState {
    DoglegState(int n, double initial_radius, double initial_mu)
        : D(n), gradient(n), gauss_newton(n), step(n), radius(initial_radius), mu(initial_mu) {}
    Eigen::VectorXd D;             ///< sqrt of the clamped diagonal of H
    Eigen::VectorXd gradient;      ///< D^-1 g
    Eigen::VectorXd gauss_newton;  ///< the (Levenberg-regularized) Gauss-Newton step
    Eigen::VectorXd step;          ///< the step tried, in the Jacobi-scaled variables
    double alpha = 0.0;            ///< the Cauchy point is -alpha gradient
    double radius;                 ///< trust region radius in the D-scaled space
    double mu;                     ///< Levenberg regularization mu D^2
    bool gauss_newton_ok = false;
    double x_norm = 0.0;           ///< |x| of the saved state (the parameter tolerance's scale)
  };

  int blockIndex(const double* x) const;
  /// Offsets of the free blocks: state blocks in the order added, then the landmarks.
  void layoutBlocks();
  bool timedEvaluate(bool linearize, double* cost, WindowSolverSummary& summary);
  /// |x| of the saved state.
  double savedNorm() const;
  /// D, the scaled gradient, the Cauchy step length and the Gauss-Newton step at the current
  /// linearization (mu raised until the reduced system is positive definite).
  void prepareDogleg(DoglegState& dl, WindowSolverSummary& summary);
  /// Takes the evaluated step (new linearization, radius and mu updated); false when the new
  /// point cannot be linearized (the previous one restored).
  bool acceptStep(double candidate, double quality, double step_norm, DoglegState& dl,
                  double* cost, WindowSolverSummary& summary);
  /// The dogleg step inside the radius (into dl.step); its length in the D-scaled space.
  static double doglegStep(DoglegState& dl);
  /// Zeroes H, g and the landmarks and evaluates the manifolds' plus Jacobians.
  void resetLinearization();
  /// The Jacobian pointers of one residual into jacobian_buffer_ (null for constant blocks).
  double** jacobianPointers(const Residual& res, int m);
  /// Jacobi scaling of H, g and the landmarks (scale_).
  void scaleSystem();
  /// Folds the robust loss into r and the ambient Jacobians (Triggs' correction).
  void correctForLoss(const Residual& res, Eigen::Map<Eigen::VectorXd>& r);
  /// Tangent Jacobians of the residual's free state blocks into pieces_; the landmark's, or null.
  const double* tangentPieces(const Residual& res, int m);
  /// Adds J^T J to the upper triangle of H and J^T r to g for pieces_.
  void addStatePieces(int m, const double* r);
  /// Adds the landmark's j^T j, j^T r and its couplings J_state^T j.
  void addLandmark(const Residual& res, int m, const double* J_landmark, const double* r);
  WindowSolverSummary solveWithCeres(const WindowSolverOptions& options);
  bool evaluateResidual(const Residual& res, double* cost, double* r, double** jacobians) const;
  /// Cost at the current values, and with `linearize` the normal equations H, g, landmarks_.
  bool evaluate(bool linearize, double* cost);
  /// Adds the residual (corrected in place for its loss) to H, g and its landmark.
  void accumulate(const Residual& res, double* r);
  /// (H + mu D^2) y = -g in the scaled variables (Schur complement on the landmarks).
  bool solveGaussNewton(double mu, Eigen::VectorXd* y);
  /// x^T H x in the scaled variables.
  double quadraticForm(const Eigen::VectorXd& x) const;
  void saveState();
  void restoreState();
  void applyStep(const Eigen::VectorXd& delta);

  std::vector<Block> blocks_;
  std::unordered_map<const double*, int> index_;
  std::vector<Residual> residuals_;
  std::vector<double*> block_data_;  ///< every residual's parameter pointers, in order
  std::vector<Bound> bounds_;

  // Linearization, in the Jacobi-scaled variables after scaleSystem().
  int num_state_ = 0;
  int num_landmarks_ = 0;
  Eigen::MatrixXd H_;  ///< state x state, full
  Eigen::VectorXd g_;  ///< state then landmark gradient
  std::vector<Landmark> landmarks_;
  Eigen::VectorXd scale_;  ///< Jacobi scaling 1 / (1 + |column|), state then landmarks
  Eigen::MatrixXd reduced_;
  std::vector<double> saved_;
  // Evaluation scratch.
  std::vector<double> residual_buffer_;
  std::vector<double> jacobian_buffer_;
  std::vector<double*> jacobian_ptrs_;
  std::vector<double> tangent_buffer_;
  std::vector<Piece> pieces_;
  std::vector<double> plus_jacobians_;  ///< per state block with a manifold, ambient x tangent
  std::vector<int> plus_offset_;
};

}  // namespace walkvio::estimator
