#include "walkvio/estimator/window_solver.hpp"

#include <ceres/ordered_groups.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace walkvio::estimator {

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMap = Eigen::Map<RowMatrix>;
using ConstRowMap = Eigen::Map<const RowMatrix>;

// Trust-region constants, Ceres' defaults for the dogleg (documented in its Solver::Options).
constexpr double kMinRelativeDecrease =
    1e-3;  // a step must realize this much of its model decrease
constexpr double kParameterTolerance = 1e-8;
constexpr double kGradientTolerance = 1e-10;
constexpr double kMinMu = 1e-8;  // Levenberg regularization of the Gauss-Newton step, mu D^2
constexpr double kMaxMu = 1.0;
constexpr double kMuIncrease = 10.0;
constexpr double kMinDiagonal = 1e-6;  // D^2 clamped to [kMinDiagonal, kMaxDiagonal]
constexpr double kMaxDiagonal = 1e32;
constexpr double kIncreaseThreshold = 0.75;  // step quality above: radius >= 3 |step|
constexpr double kDecreaseThreshold = 0.25;  // below: radius halved

double elapsedS(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Triggs' correction of a robust residual (Ceres' Corrector): with s = |r|^2 and rho', rho'',
/// r~ = sqrt(rho') / (1 - alpha) r and J~ = sqrt(rho') (I - alpha r r^T / s) J, where
/// alpha = 1 - sqrt(1 + 2 s rho'' / rho'); alpha = 0 when rho'' <= 0 (Huber, Cauchy).
struct Corrector {
  double sqrt_rho1 = 1.0;
  double residual_scaling = 1.0;
  double alpha_sq_norm = 0.0;

  Corrector(double s, const double rho[3]) {
    sqrt_rho1 = std::sqrt(rho[1]);
    if (s == 0.0 || rho[2] <= 0.0) {
      residual_scaling = sqrt_rho1;
      return;
    }
    const double alpha = 1.0 - std::sqrt(1.0 + 2.0 * s * rho[2] / rho[1]);
    residual_scaling = sqrt_rho1 / (1.0 - alpha);
    alpha_sq_norm = alpha / s;
  }
  /// J (m x n, row-major) with r the uncorrected residual.
  void correctJacobian(const Eigen::Ref<const Eigen::VectorXd>& r, RowMap J) const {
    if (alpha_sq_norm == 0.0) {
      J *= sqrt_rho1;
      return;
    }
    const Eigen::RowVectorXd rtJ = r.transpose() * J;
    J = sqrt_rho1 * (J - alpha_sq_norm * r * rtJ);
  }
};

// Fixed-size kernels for the window's sizes: residuals of 2, 3, 4 and 15 rows, state blocks of
// 6 (pose tangent) and 9 (speed and biases); dynamic Eigen products otherwise.
template <int M, int A, int B>
void addJtJFixed(const double* Ja, const double* Jb, double* dst, Eigen::Index stride) {
  Eigen::Map<Eigen::Matrix<double, A, B>, 0, Eigen::OuterStride<>> H(dst,
                                                                     Eigen::OuterStride<>(stride));
  H.noalias() += Eigen::Map<const Eigen::Matrix<double, M, A, Eigen::RowMajor>>(Ja).transpose() *
                 Eigen::Map<const Eigen::Matrix<double, M, B, Eigen::RowMajor>>(Jb);
}

template <int M>
bool addJtJSized(int da, int db, const double* Ja, const double* Jb, double* dst,
                 Eigen::Index stride) {
  if (da == 6 && db == 6)
    addJtJFixed<M, 6, 6>(Ja, Jb, dst, stride);
  else if (da == 6 && db == 9)
    addJtJFixed<M, 6, 9>(Ja, Jb, dst, stride);
  else if (da == 9 && db == 6)
    addJtJFixed<M, 9, 6>(Ja, Jb, dst, stride);
  else if (da == 9 && db == 9)
    addJtJFixed<M, 9, 9>(Ja, Jb, dst, stride);
  else
    return false;
  return true;
}

/// dst (da x db block of a column-major matrix with `stride`) += Ja^T Jb, J row-major m x d.
void addJtJ(int m, int da, int db, const double* Ja, const double* Jb, double* dst,
            Eigen::Index stride) {
  const bool done = (m == 2 && addJtJSized<2>(da, db, Ja, Jb, dst, stride)) ||
                    (m == 3 && addJtJSized<3>(da, db, Ja, Jb, dst, stride)) ||
                    (m == 4 && addJtJSized<4>(da, db, Ja, Jb, dst, stride)) ||
                    (m == 15 && addJtJSized<15>(da, db, Ja, Jb, dst, stride));
  if (done) return;
  Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>> H(dst, da, db, Eigen::OuterStride<>(stride));
  H.noalias() += ConstRowMap(Ja, m, da).transpose() * ConstRowMap(Jb, m, db);
}

/// out (d) += J^T v, J row-major m x d.
void addJtv(int m, int d, const double* J, const double* v, double* out) {
  Eigen::Map<Eigen::VectorXd> o(out, d);
  const Eigen::Map<const Eigen::VectorXd> vv(v, m);
  if (d == 6 && m == 2) {
    o.noalias() += Eigen::Map<const Eigen::Matrix<double, 2, 6, Eigen::RowMajor>>(J).transpose() *
                   Eigen::Map<const Eigen::Vector2d>(v);
  } else if (d == 6 && m == 4) {
    o.noalias() += Eigen::Map<const Eigen::Matrix<double, 4, 6, Eigen::RowMajor>>(J).transpose() *
                   Eigen::Map<const Eigen::Vector4d>(v);
  } else {
    o.noalias() += ConstRowMap(J, m, d).transpose() * vv;
  }
}

/// J_tangent = J_ambient P for the pose manifold (7 -> 6) at the common row counts.
void toTangent(int m, int ambient, int tangent, const double* J_amb, const double* P, double* out) {
  using P76 = Eigen::Matrix<double, 7, 6, Eigen::RowMajor>;
  if (ambient == 7 && tangent == 6 && m == 2) {
    Eigen::Map<Eigen::Matrix<double, 2, 6, Eigen::RowMajor>>(out).noalias() =
        Eigen::Map<const Eigen::Matrix<double, 2, 7, Eigen::RowMajor>>(J_amb) *
        Eigen::Map<const P76>(P);
  } else if (ambient == 7 && tangent == 6 && m == 4) {
    Eigen::Map<Eigen::Matrix<double, 4, 6, Eigen::RowMajor>>(out).noalias() =
        Eigen::Map<const Eigen::Matrix<double, 4, 7, Eigen::RowMajor>>(J_amb) *
        Eigen::Map<const P76>(P);
  } else {
    RowMap(out, m, tangent).noalias() =
        ConstRowMap(J_amb, m, ambient) * ConstRowMap(P, ambient, tangent);
  }
}

}  // namespace

void WindowSolver::addStateBlock(double* x, int ambient_size, const ceres::Manifold* manifold) {
  if (index_.count(x) != 0) return;
  Block b;
  b.x = x;
  b.ambient = ambient_size;
  b.tangent = manifold != nullptr ? manifold->TangentSize() : ambient_size;
  b.manifold = manifold;
  if (b.tangent > 9) throw std::invalid_argument("WindowSolver: state blocks have at most 9 dof");
  index_.emplace(x, static_cast<int>(blocks_.size()));
  blocks_.push_back(b);
}

void WindowSolver::addLandmarkBlock(double* x) {
  if (index_.count(x) != 0) return;
  Block b;
  b.x = x;
  b.ambient = 1;
  b.tangent = 1;
  b.landmark = true;
  index_.emplace(x, static_cast<int>(blocks_.size()));
  blocks_.push_back(b);
}

void WindowSolver::setBlockConstant(double* x) {
  blocks_[static_cast<std::size_t>(blockIndex(x))].constant = true;
}

void WindowSolver::setBounds(double* x, int index, double lower, double upper) {
  const Block& b = blocks_[static_cast<std::size_t>(blockIndex(x))];
  if (b.manifold != nullptr || index < 0 || index >= b.ambient) {
    throw std::invalid_argument("WindowSolver: bounds need a Euclidean block and a valid index");
  }
  bounds_.push_back({x, index, lower, upper});
}

int WindowSolver::blockIndex(const double* x) const {
  const auto it = index_.find(x);
  if (it == index_.end()) throw std::invalid_argument("WindowSolver: unknown parameter block");
  return it->second;
}

WindowSolver::ResidualId WindowSolver::addResidual(std::unique_ptr<ceres::CostFunction> cost,
                                                   const ceres::LossFunction* loss,
                                                   const std::vector<double*>& blocks) {
  const std::vector<int32_t>& sizes = cost->parameter_block_sizes();
  if (sizes.size() != blocks.size()) {
    throw std::invalid_argument("WindowSolver: the cost function takes " +
                                std::to_string(sizes.size()) + " blocks, given " +
                                std::to_string(blocks.size()));
  }
  Residual res;
  res.loss = loss;
  res.first = block_data_.size();
  block_data_.insert(block_data_.end(), blocks.begin(), blocks.end());
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const int b = blockIndex(blocks[k]);
    const Block& block = blocks_[static_cast<std::size_t>(b)];
    if (block.ambient != sizes[k]) {
      throw std::invalid_argument("WindowSolver: block " + std::to_string(k) + " has size " +
                                  std::to_string(block.ambient) + ", the cost function expects " +
                                  std::to_string(sizes[k]));
    }
    if (block.landmark) {
      if (res.landmark >= 0)
        throw std::invalid_argument("WindowSolver: two landmarks in a residual");
      res.landmark = b;
    }
    res.blocks.push_back(b);
  }
  res.cost = std::move(cost);
  residuals_.push_back(std::move(res));
  return residuals_.size() - 1;
}

void WindowSolver::removeResidual(ResidualId id) { residuals_.at(id).active = false; }

bool WindowSolver::evaluateResidual(const Residual& res, double* cost, double* r,
                                    double** jacobians) const {
  const int m = res.cost->num_residuals();
  if (!res.cost->Evaluate(block_data_.data() + res.first, r, jacobians)) return false;
  double s = 0.0;
  for (int i = 0; i < m; ++i) s += r[i] * r[i];
  if (!std::isfinite(s)) return false;
  if (res.loss == nullptr) {
    *cost = 0.5 * s;
  } else {
    double rho[3];
    res.loss->Evaluate(s, rho);
    *cost = 0.5 * rho[0];
  }
  return std::isfinite(*cost);
}

bool WindowSolver::residualCost(ResidualId id, double* cost) const {
  const Residual& res = residuals_.at(id);
  std::vector<double> r(static_cast<std::size_t>(res.cost->num_residuals()));
  return evaluateResidual(res, cost, r.data(), nullptr);
}

bool WindowSolver::totalCost(double* cost) const {
  *cost = 0.0;
  std::vector<double> r;
  for (const Residual& res : residuals_) {
    if (!res.active) continue;
    r.resize(static_cast<std::size_t>(res.cost->num_residuals()));
    double c = 0.0;
    if (!evaluateResidual(res, &c, r.data(), nullptr)) return false;
    *cost += c;
  }
  return true;
}

void WindowSolver::resetLinearization() {
  H_.setZero(num_state_, num_state_);
  g_.setZero(num_state_ + num_landmarks_);
  landmarks_.resize(static_cast<std::size_t>(num_landmarks_));
  for (Landmark& l : landmarks_) {
    l.h = 0.0;
    l.g = 0.0;
    l.couplings.clear();
  }
  // dx_ambient / d tangent of every manifold block at the linearization point.
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const Block& block = blocks_[b];
    if (block.manifold == nullptr || block.constant) continue;
    block.manifold->PlusJacobian(block.x, plus_jacobians_.data() + plus_offset_[b]);
  }
}

double** WindowSolver::jacobianPointers(const Residual& res, int m) {
  std::size_t need = 0;
  for (const int b : res.blocks) {
    need += static_cast<std::size_t>(m * blocks_[static_cast<std::size_t>(b)].ambient);
  }
  if (jacobian_buffer_.size() < need) jacobian_buffer_.resize(need);
  jacobian_ptrs_.resize(res.blocks.size());
  std::size_t at = 0;
  for (std::size_t k = 0; k < res.blocks.size(); ++k) {
    const Block& block = blocks_[static_cast<std::size_t>(res.blocks[k])];
    jacobian_ptrs_[k] = block.constant ? nullptr : jacobian_buffer_.data() + at;
    at += static_cast<std::size_t>(m * block.ambient);
  }
  return jacobian_ptrs_.data();
}

void WindowSolver::scaleSystem() {
  scale_.resize(num_state_ + num_landmarks_);
  for (int i = 0; i < num_state_; ++i) scale_[i] = 1.0 / (1.0 + std::sqrt(H_(i, i)));
  for (int l = 0; l < num_landmarks_; ++l) {
    scale_[num_state_ + l] = 1.0 / (1.0 + std::sqrt(landmarks_[static_cast<std::size_t>(l)].h));
  }
  const auto s_state = scale_.head(num_state_);
  H_ = s_state.asDiagonal() * H_ * s_state.asDiagonal();
  g_.array() *= scale_.array();
  for (int l = 0; l < num_landmarks_; ++l) {
    Landmark& lm = landmarks_[static_cast<std::size_t>(l)];
    const double sl = scale_[num_state_ + l];
    lm.h *= sl * sl;
    for (Coupling& c : lm.couplings) {
      c.w.head(c.dim).array() *= sl * s_state.segment(c.offset, c.dim).array();
    }
  }
}

bool WindowSolver::evaluate(bool linearize, double* cost) {
  *cost = 0.0;
  if (linearize) resetLinearization();
  for (const Residual& res : residuals_) {
    if (!res.active) continue;
    const int m = res.cost->num_residuals();
    residual_buffer_.resize(static_cast<std::size_t>(m));
    double** jacobians = linearize ? jacobianPointers(res, m) : nullptr;
    double c = 0.0;
    if (!evaluateResidual(res, &c, residual_buffer_.data(), jacobians)) return false;
    *cost += c;
    if (linearize) accumulate(res, residual_buffer_.data());
  }
  if (!std::isfinite(*cost)) return false;
  if (linearize) {
    for (int l = 0; l < num_landmarks_; ++l)
      g_[num_state_ + l] = landmarks_[static_cast<std::size_t>(l)].g;
    H_.triangularView<Eigen::StrictlyLower>() = H_.transpose();
    if (!H_.allFinite() || !g_.allFinite()) return false;
    scaleSystem();  // Jacobi scaling of every variable
  }
  return true;
}

void WindowSolver::correctForLoss(const Residual& res, Eigen::Map<Eigen::VectorXd>& r) {
  const int m = res.cost->num_residuals();
  double rho[3];
  const double s = r.squaredNorm();
  res.loss->Evaluate(s, rho);
  const Corrector corrector(s, rho);
  // r is corrected only after the Jacobians, which need the uncorrected one.
  std::size_t at = 0;
  for (const int b : res.blocks) {
    const Block& block = blocks_[static_cast<std::size_t>(b)];
    if (!block.constant) {
      corrector.correctJacobian(r, RowMap(jacobian_buffer_.data() + at, m, block.ambient));
    }
    at += static_cast<std::size_t>(m * block.ambient);
  }
  r *= corrector.residual_scaling;
}

const double* WindowSolver::tangentPieces(const Residual& res, int m) {
  tangent_buffer_.resize(jacobian_buffer_.size());
  pieces_.clear();
  const double* J_landmark = nullptr;
  std::size_t at = 0;
  std::size_t at_t = 0;
  for (const int b : res.blocks) {
    const Block& block = blocks_[static_cast<std::size_t>(b)];
    const double* J_amb = jacobian_buffer_.data() + at;
    at += static_cast<std::size_t>(m * block.ambient);
    if (block.constant) continue;
    const double* J_tan = J_amb;
    if (block.manifold != nullptr) {
      double* out = tangent_buffer_.data() + at_t;
      toTangent(m, block.ambient, block.tangent, J_amb,
                plus_jacobians_.data() + plus_offset_[static_cast<std::size_t>(b)], out);
      at_t += static_cast<std::size_t>(m * block.tangent);
      J_tan = out;
    }
    if (block.landmark) {
      J_landmark = J_tan;
    } else {
      pieces_.push_back({block.offset, block.tangent, J_tan});
    }
  }
  return J_landmark;
}

void WindowSolver::addStatePieces(int m, const double* r) {
  // The upper triangle of H only (offset of the row block <= that of the column block).
  const Eigen::Index stride = H_.outerStride();
  for (std::size_t a = 0; a < pieces_.size(); ++a) {
    const Piece& pa = pieces_[a];
    addJtv(m, pa.dim, pa.J, r, g_.data() + pa.offset);
    for (std::size_t b = a; b < pieces_.size(); ++b) {
      const Piece& lo = pieces_[b].offset < pa.offset ? pieces_[b] : pa;
      const Piece& hi = pieces_[b].offset < pa.offset ? pa : pieces_[b];
      addJtJ(m, lo.dim, hi.dim, lo.J, hi.J, H_.data() + hi.offset * stride + lo.offset, stride);
    }
  }
}

void WindowSolver::addLandmark(const Residual& res, int m, const double* J_landmark,
                               const double* r_raw) {
  const Eigen::Map<const Eigen::VectorXd> j(J_landmark, m);
  const Eigen::Map<const Eigen::VectorXd> r(r_raw, m);
  const int l = blocks_[static_cast<std::size_t>(res.landmark)].offset;
  Landmark& lm = landmarks_[static_cast<std::size_t>(l)];
  lm.h += j.squaredNorm();
  lm.g += j.dot(r);
  for (const Piece& pa : pieces_) {
    auto it = std::find_if(lm.couplings.begin(), lm.couplings.end(),
                           [&](const Coupling& c) { return c.offset == pa.offset; });
    if (it == lm.couplings.end()) {
      Coupling c;
      c.offset = pa.offset;
      c.dim = pa.dim;
      c.w.setZero();
      lm.couplings.push_back(c);
      it = lm.couplings.end() - 1;
    }
    addJtv(m, pa.dim, pa.J, j.data(), it->w.data());
  }
}

void WindowSolver::accumulate(const Residual& res, double* r_raw) {
  const int m = res.cost->num_residuals();
  Eigen::Map<Eigen::VectorXd> r(r_raw, m);
  // Robust loss: correct the residual and the Jacobians (Gauss-Newton model of rho).
  if (res.loss != nullptr) correctForLoss(res, r);
  const double* J_landmark = tangentPieces(res, m);
  addStatePieces(m, r.data());
  if (J_landmark != nullptr) addLandmark(res, m, J_landmark, r.data());
}

bool WindowSolver::solveGaussNewton(double mu, Eigen::VectorXd* y) {
  const int n = num_state_;
  // D^2 = clamp(diag(H), kMinDiagonal, kMaxDiagonal) in the scaled variables.
  auto d2 = [](double h) { return std::clamp(h, kMinDiagonal, kMaxDiagonal); };
  reduced_ = H_;
  for (int i = 0; i < n; ++i) reduced_(i, i) += mu * d2(H_(i, i));
  Eigen::VectorXd rhs = -g_.head(n);
  std::vector<double> c(landmarks_.size());
  for (std::size_t l = 0; l < landmarks_.size(); ++l) {
    const Landmark& lm = landmarks_[l];
    c[l] = lm.h + mu * d2(lm.h);
    const double b_l = -g_[n + static_cast<int>(l)];
    // Lower triangle only (what the Cholesky reads): row block offset >= column block offset.
    const double inv_c = 1.0 / c[l];
    for (const Coupling& ca : lm.couplings) {
      rhs.segment(ca.offset, ca.dim) -= ca.w.head(ca.dim) * (b_l * inv_c);
      const Eigen::Matrix<double, 9, 1> wa = ca.w * inv_c;
      for (const Coupling& cb : lm.couplings) {
        if (ca.offset < cb.offset) continue;
        if (ca.dim == 6 && cb.dim == 6) {
          reduced_.block<6, 6>(ca.offset, cb.offset).noalias() -=
              wa.head<6>() * cb.w.head<6>().transpose();
        } else {
          reduced_.block(ca.offset, cb.offset, ca.dim, cb.dim).noalias() -=
              wa.head(ca.dim) * cb.w.head(cb.dim).transpose();
        }
      }
    }
  }
  y->resize(n + num_landmarks_);
  if (n > 0) {
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(reduced_);
    if (llt.info() != Eigen::Success) return false;
    y->head(n) = llt.solve(rhs);
  }
  for (std::size_t l = 0; l < landmarks_.size(); ++l) {
    const Landmark& lm = landmarks_[l];
    double b_l = -g_[n + static_cast<int>(l)];
    for (const Coupling& ca : lm.couplings)
      b_l -= ca.w.head(ca.dim).dot(y->segment(ca.offset, ca.dim));
    (*y)[n + static_cast<int>(l)] = b_l / c[l];
  }
  return y->allFinite();
}

double WindowSolver::quadraticForm(const Eigen::VectorXd& x) const {
  const int n = num_state_;
  double q = n > 0 ? x.head(n).dot(H_ * x.head(n)) : 0.0;
  for (std::size_t l = 0; l < landmarks_.size(); ++l) {
    const Landmark& lm = landmarks_[l];
    const double xl = x[n + static_cast<int>(l)];
    double cross = 0.0;
    for (const Coupling& ca : lm.couplings)
      cross += ca.w.head(ca.dim).dot(x.segment(ca.offset, ca.dim));
    q += lm.h * xl * xl + 2.0 * xl * cross;
  }
  return q;
}

void WindowSolver::saveState() {
  saved_.clear();
  for (const Block& b : blocks_) {
    if (!b.constant) saved_.insert(saved_.end(), b.x, b.x + b.ambient);
  }
}

void WindowSolver::restoreState() {
  std::size_t at = 0;
  for (const Block& b : blocks_) {
    if (b.constant) continue;
    std::copy(saved_.begin() + static_cast<std::ptrdiff_t>(at),
              saved_.begin() + static_cast<std::ptrdiff_t>(at) + b.ambient, b.x);
    at += static_cast<std::size_t>(b.ambient);
  }
}

void WindowSolver::applyStep(const Eigen::VectorXd& delta) {
  std::size_t at = 0;
  for (const Block& b : blocks_) {
    if (b.constant) continue;
    const double* x0 = saved_.data() + at;
    const double* d = b.landmark ? delta.data() + num_state_ + b.offset : delta.data() + b.offset;
    if (b.manifold != nullptr) {
      b.manifold->Plus(x0, d, b.x);
    } else {
      for (int i = 0; i < b.ambient; ++i) b.x[i] = x0[i] + d[i];
    }
    at += static_cast<std::size_t>(b.ambient);
  }
}

WindowSolverSummary WindowSolver::solveWithCeres(const WindowSolverOptions& options) {
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.disable_all_safety_checks = true;
  ceres::Problem problem(problem_options);
  // A group is a std::set ordered by address, so every state block gets a group of its own: one
  // group would order the reduced system by heap layout and make runs differ in the last bit.
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  int group = 1;
  bool any_landmark = false;
  for (const Block& b : blocks_) {
    problem.AddParameterBlock(b.x, b.ambient, const_cast<ceres::Manifold*>(b.manifold));
    if (b.constant) problem.SetParameterBlockConstant(b.x);
    ordering->AddElementToGroup(b.x, b.landmark ? 0 : group++);
    any_landmark = any_landmark || b.landmark;
  }
  for (const Bound& bound : bounds_) {
    problem.SetParameterLowerBound(bound.x, bound.index, bound.lower);
    problem.SetParameterUpperBound(bound.x, bound.index, bound.upper);
  }
  for (const Residual& res : residuals_) {
    if (!res.active) continue;
    problem.AddResidualBlock(res.cost.get(), const_cast<ceres::LossFunction*>(res.loss),
                             block_data_.data() + res.first, static_cast<int>(res.blocks.size()));
  }
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_SCHUR;
  // Without landmarks (leg-inertial) Ceres picks its own elimination set.
  if (any_landmark) solver_options.linear_solver_ordering = std::move(ordering);
  solver_options.trust_region_strategy_type = ceres::DOGLEG;
  solver_options.initial_trust_region_radius = options.initial_trust_region_radius;
  solver_options.max_num_iterations = options.max_num_iterations;
  solver_options.max_solver_time_in_seconds = options.max_solver_time_s;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.num_threads = 1;
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(solver_options, &problem, &ceres_summary);

  WindowSolverSummary summary;
  summary.usable = ceres_summary.IsSolutionUsable();
  for (std::size_t k = 1; k < ceres_summary.iterations.size(); ++k) {
    ++summary.tried_steps;
    if (ceres_summary.iterations[k].step_is_successful) ++summary.accepted_steps;
  }
  summary.initial_cost = ceres_summary.initial_cost;
  summary.final_cost = ceres_summary.final_cost;
  if (!ceres_summary.iterations.empty() && ceres_summary.final_cost > 0.0) {
    summary.last_relative_cost_change =
        ceres_summary.iterations.back().cost_change / ceres_summary.final_cost;
  }
  summary.num_residual_blocks = ceres_summary.num_residual_blocks;
  summary.evaluation_ms = 1e3 * (ceres_summary.residual_evaluation_time_in_seconds +
                                 ceres_summary.jacobian_evaluation_time_in_seconds);
  summary.linear_solver_ms = 1e3 * ceres_summary.linear_solver_time_in_seconds;
  summary.total_ms = 1e3 * ceres_summary.total_time_in_seconds;
  return summary;
}

void WindowSolver::layoutBlocks() {
  // Free state blocks in the order added, then the landmarks.
  num_state_ = 0;
  num_landmarks_ = 0;
  plus_offset_.assign(blocks_.size(), 0);
  std::size_t plus_size = 0;
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    Block& block = blocks_[b];
    if (block.constant) continue;
    if (block.landmark) {
      block.offset = num_landmarks_++;
    } else {
      block.offset = num_state_;
      num_state_ += block.tangent;
      if (block.manifold != nullptr) {
        plus_offset_[b] = static_cast<int>(plus_size);
        plus_size += static_cast<std::size_t>(block.ambient * block.tangent);
      }
    }
  }
  plus_jacobians_.assign(plus_size, 0.0);
}

bool WindowSolver::timedEvaluate(bool linearize, double* cost, WindowSolverSummary& summary) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = evaluate(linearize, cost);
  summary.evaluation_ms += 1e3 * elapsedS(t0);
  return ok;
}

double WindowSolver::savedNorm() const {
  double x_norm = 0.0;
  for (const double v : saved_) x_norm += v * v;
  return std::sqrt(x_norm);
}

void WindowSolver::prepareDogleg(DoglegState& dl, WindowSolverSummary& summary) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < num_state_; ++i)
    dl.D[i] = std::sqrt(std::clamp(H_(i, i), kMinDiagonal, kMaxDiagonal));
  for (int l = 0; l < num_landmarks_; ++l) {
    dl.D[num_state_ + l] = std::sqrt(
        std::clamp(landmarks_[static_cast<std::size_t>(l)].h, kMinDiagonal, kMaxDiagonal));
  }
  // Gradient in the D-scaled space, and the Cauchy point -alpha gradient:
  // alpha = |D^-1 g|^2 / |J D^-2 g|^2.
  dl.gradient = g_.array() / dl.D.array();
  const Eigen::VectorXd v = dl.gradient.array() / dl.D.array();
  const double curvature = quadraticForm(v);
  dl.alpha = curvature > 0.0 ? dl.gradient.squaredNorm() / curvature : 0.0;
  dl.gauss_newton_ok = false;
  while (dl.mu <= kMaxMu) {
    if (solveGaussNewton(dl.mu, &dl.gauss_newton)) {
      dl.gauss_newton_ok = true;
      break;
    }
    dl.mu *= kMuIncrease;
  }
  summary.linear_solver_ms += 1e3 * elapsedS(t0);
}

double WindowSolver::doglegStep(DoglegState& dl) {
  // Dogleg in the D-scaled space: a = Cauchy point, b = Gauss-Newton step.
  const Eigen::VectorXd b = dl.D.array() * dl.gauss_newton.array();
  const double gradient_norm = dl.gradient.norm();
  const double radius = dl.radius;
  if (b.norm() <= radius) {
    dl.step = dl.gauss_newton;
    return b.norm();
  }
  if (gradient_norm * dl.alpha >= radius) {
    dl.step = -(radius / gradient_norm) * dl.gradient.array() / dl.D.array();
    return radius;
  }
  // |a + beta (b - a)| = radius, beta in [0, 1].
  const Eigen::VectorXd a = -dl.alpha * dl.gradient;
  const double a2 = a.squaredNorm();
  const double b_dot_a = b.dot(a);
  const double bma2 = a2 - 2.0 * b_dot_a + b.squaredNorm();
  const double c = b_dot_a - a2;
  const double d = std::sqrt(c * c + bma2 * (radius * radius - a2));
  const double beta = c <= 0.0 ? (d - c) / bma2 : (radius * radius - a2) / (d + c);
  dl.step = (a + beta * (b - a)).array() / dl.D.array();
  return radius;
}

bool WindowSolver::acceptStep(double candidate, double quality, double step_norm,
                              DoglegState& dl, double* cost, WindowSolverSummary& summary) {
  ++summary.accepted_steps;
  summary.last_relative_cost_change = *cost > 0.0 ? (*cost - candidate) / *cost : 0.0;
  if (!timedEvaluate(true, cost, summary)) {
    restoreState();
    timedEvaluate(false, cost, summary);
    return false;
  }
  saveState();
  dl.x_norm = savedNorm();
  if (quality < kDecreaseThreshold) dl.radius *= 0.5;
  if (quality > kIncreaseThreshold) dl.radius = std::max(dl.radius, 3.0 * step_norm);
  dl.mu = std::max(kMinMu, 2.0 * dl.mu / kMuIncrease);
  return true;
}

WindowSolverSummary WindowSolver::solve(const WindowSolverOptions& options) {
  if (options.backend == WindowSolverBackend::kCeres || !bounds_.empty()) {
    return solveWithCeres(options);
  }
  const auto start = std::chrono::steady_clock::now();
  WindowSolverSummary summary;
  layoutBlocks();
  for (const Residual& res : residuals_) summary.num_residual_blocks += res.active ? 1 : 0;
  const int n = num_state_ + num_landmarks_;

  double cost = 0.0;
  if (!timedEvaluate(true, &cost, summary)) {
    summary.total_ms = 1e3 * elapsedS(start);
    return summary;
  }
  summary.usable = true;
  summary.initial_cost = cost;
  saveState();
  DoglegState dl(n, options.initial_trust_region_radius, kMinMu);
  dl.x_norm = savedNorm();
  bool reuse = false;
  while (summary.tried_steps < options.max_num_iterations && n > 0) {
    if (elapsedS(start) >= options.max_solver_time_s) break;
    if ((g_.array() / scale_.array()).abs().maxCoeff() <= kGradientTolerance) break;
    if (!reuse) {
      prepareDogleg(dl, summary);
      reuse = true;
    }
    if (!dl.gauss_newton_ok) break;
    const double step_norm = doglegStep(dl);
    ++summary.tried_steps;
    const double model_decrease = -(g_.dot(dl.step) + 0.5 * quadraticForm(dl.step));
    const Eigen::VectorXd delta = scale_.array() * dl.step.array();
    applyStep(delta);
    double candidate = std::numeric_limits<double>::infinity();
    const bool evaluated = timedEvaluate(false, &candidate, summary);
    if (!evaluated) candidate = std::numeric_limits<double>::infinity();
    if (delta.norm() <= kParameterTolerance * (dl.x_norm + kParameterTolerance)) {
      restoreState();
      break;
    }
    if (evaluated && std::abs(cost - candidate) <= options.function_tolerance * std::abs(cost)) {
      restoreState();  // converged; the candidate changes the cost by nothing that matters
      summary.last_relative_cost_change = cost > 0.0 ? (cost - candidate) / cost : 0.0;
      break;
    }
    const double quality = model_decrease > 0.0 ? (cost - candidate) / model_decrease : -1.0;
    if (!(evaluated && quality > kMinRelativeDecrease)) {
      restoreState();
      dl.radius *= 0.5;
      continue;
    }
    if (!acceptStep(candidate, quality, step_norm, dl, &cost, summary)) break;
    reuse = false;
  }
  summary.final_cost = cost;
  summary.total_ms = 1e3 * elapsedS(start);
  return summary;
}

}  // namespace walkvio::estimator
