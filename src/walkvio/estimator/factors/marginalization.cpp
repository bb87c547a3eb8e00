#include "walkvio/estimator/factors/marginalization.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>

#include "walkvio/core/so3.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"

namespace walkvio::estimator {

int tangentSize(BlockKind kind, int ambient_size) {
  return kind == BlockKind::kPose ? kPoseTangentSize : ambient_size;
}

void Marginalizer::setBlockKind(const double* block, BlockKind kind) {
  kinds_.emplace_back(block, kind);
}

void Marginalizer::setBlockConstant(const double* block) { constants_.push_back(block); }

void Marginalizer::addTerm(MarginalizationTerm term) { terms_.push_back(std::move(term)); }

namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct BlockInfo {
  BlockKind kind = BlockKind::kEuclidean;
  int ambient = 0;
  int tangent = 0;
  bool drop = false;
  bool constant = false;  ///< held constant: no Jacobian, not in the prior
  int offset = -1;        ///< in the stacked tangent vector
};

/// Folds a robust loss into residual and Jacobian (Triggs et al., "Bundle adjustment - a modern
/// synthesis", sec. 4.3): the scaled pair has the loss's gradient and Gauss-Newton Hessian.
void applyLoss(const ceres::LossFunction& loss, Eigen::VectorXd& r,
               std::vector<Eigen::MatrixXd>& jacobians) {
  const double s = r.squaredNorm();
  double rho[3];
  loss.Evaluate(s, rho);
  const double sqrt_rho1 = std::sqrt(std::max(rho[1], 0.0));
  double alpha = 0.0;
  if (s > 0.0 && rho[2] < 0.0 && rho[1] > 0.0) {
    const double d = 1.0 + 2.0 * s * rho[2] / rho[1];
    alpha = d > 0.0 ? 1.0 - std::sqrt(d) : 0.0;
  }
  const double residual_scale = alpha < 1.0 ? sqrt_rho1 / (1.0 - alpha) : 0.0;
  for (Eigen::MatrixXd& J : jacobians) {
    if (alpha > 0.0) {
      J = sqrt_rho1 * (J - alpha / s * r * (r.transpose() * J));
    } else {
      J *= sqrt_rho1;
    }
  }
  r *= residual_scale;
}

/// H, b of the kept blocks after eliminating the first m (dropped) tangent coordinates.
struct SchurComplement {
  Eigen::MatrixXd H;
  Eigen::VectorXd b;
};

/// The Schur complement H_kk - H_km H_mm^+ H_mk, b_k - H_km H_mm^+ b_m, in two steps:
///  1. dropped 1-dim blocks that share no factor with another dropped 1-dim block (the inverse
///     depths of the landmarks anchored in the dropped frame: they couple with the frame's pose
///     and the kept frames, never with each other) are eliminated one by one,
///     H <- H - H_:l H_l: / H_ll over H_:l's nonzeros (O(nnz^2) each); this is exact Gaussian
///     elimination, the updates of the dropped frame's entries included;
///  2. the rest of the dropped block (the frame's pose and speed/biases: a few dimensions) with
///     an eigen-decomposition pseudo-inverse (eigenvalues below the threshold carry nothing).
/// A 1-dim block with H_ll below the threshold carries no information and is just removed.
/// `one_dim[a]` (a < m) marks the coordinates that are 1-dim dropped blocks.
SchurComplement eliminate(Eigen::MatrixXd& H, Eigen::VectorXd& g, int m, double threshold,
                          const std::vector<bool>& one_dim) {
  const int n = static_cast<int>(H.rows());
  std::vector<int> candidates;
  for (int a = 0; a < m; ++a) {
    if (one_dim[static_cast<std::size_t>(a)]) candidates.push_back(a);
  }
  std::vector<bool> scalar(static_cast<std::size_t>(m), false);
  for (const int a : candidates) {
    bool coupled = false;
    for (const int b : candidates) coupled = coupled || (b != a && H(a, b) != 0.0);
    scalar[static_cast<std::size_t>(a)] = !coupled;
  }
  std::vector<int> nonzero;
  for (int l = 0; l < m; ++l) {
    if (!scalar[static_cast<std::size_t>(l)]) continue;
    const double h = H(l, l);
    if (!(h > threshold)) continue;
    nonzero.clear();
    for (int i = 0; i < n; ++i) {  // other scalars have H(i, l) = 0: kept and step-2 blocks
      if (i != l && H(i, l) != 0.0) nonzero.push_back(i);
    }
    for (const int i : nonzero) {
      const double f = H(i, l) / h;
      g(i) -= f * g(l);
      for (const int j : nonzero) H(i, j) -= f * H(l, j);
    }
  }
  std::vector<int> rest;  // dropped coordinates of step 2
  for (int a = 0; a < m; ++a) {
    if (!scalar[static_cast<std::size_t>(a)]) rest.push_back(a);
  }
  const int k = n - m;
  SchurComplement out{H.bottomRightCorner(k, k), g.tail(k)};
  if (rest.empty()) return out;
  const int d = static_cast<int>(rest.size());
  Eigen::MatrixXd Hmm(d, d), Hkm(k, d);
  Eigen::VectorXd gm(d);
  for (int a = 0; a < d; ++a) {
    gm(a) = g(rest[static_cast<std::size_t>(a)]);
    Hkm.col(a) = H.col(rest[static_cast<std::size_t>(a)]).tail(k);
    for (int b = 0; b < d; ++b) {
      Hmm(a, b) = H(rest[static_cast<std::size_t>(a)], rest[static_cast<std::size_t>(b)]);
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (Hmm + Hmm.transpose()));
  const Eigen::VectorXd ev = es.eigenvalues();
  const Eigen::VectorXd ev_inv = (ev.array() > threshold).select(ev.array().inverse(), 0.0);
  const Eigen::MatrixXd Hmm_inv = es.eigenvectors() * ev_inv.asDiagonal() * es.eigenvectors().transpose();
  const Eigen::MatrixXd HkmHinv = Hkm * Hmm_inv;
  out.H.noalias() -= HkmHinv * Hkm.transpose();
  out.b.noalias() -= HkmHinv * gm;
  return out;
}

/// The blocks of all terms: their info, first-seen order (a deterministic layout), the info of
/// each term's blocks in term order (map nodes stay put), and the offsets: dropped coordinates
/// first (m of them), then the kept ones (k).
struct BlockLayout {
  std::map<const double*, BlockInfo> blocks;
  std::vector<const double*> order;
  std::vector<BlockInfo*> term_blocks;
  std::vector<bool> one_dim;  ///< per dropped coordinate: a 1-dim dropped block
  int m = 0;
  int k = 0;
};

void collectBlocks(const std::vector<MarginalizationTerm>& terms,
                   const std::vector<std::pair<const double*, BlockKind>>& kinds,
                   const std::vector<const double*>& constants, BlockLayout& layout) {
  // The terms' blocks in term order, looked up once: a window has thousands of terms, and the
  // accumulation would repeat every lookup.
  for (const MarginalizationTerm& term : terms) {
    const auto& sizes = term.cost->parameter_block_sizes();
    for (std::size_t b = 0; b < term.parameter_blocks.size(); ++b) {
      const double* address = term.parameter_blocks[b];
      auto [it, inserted] = layout.blocks.try_emplace(address);
      layout.term_blocks.push_back(&it->second);
      if (inserted) {
        layout.order.push_back(address);
        it->second.ambient = sizes[b];
        for (const auto& [ptr, kind] : kinds) {
          if (ptr == address) it->second.kind = kind;
        }
        it->second.tangent = tangentSize(it->second.kind, sizes[b]);
        it->second.constant =
            std::find(constants.begin(), constants.end(), address) != constants.end();
      }
      if (term.drop[b]) it->second.drop = true;
    }
  }
}

void assignOffsets(BlockLayout& layout) {
  for (const double* address : layout.order) {
    BlockInfo& info = layout.blocks[address];
    if (info.drop && !info.constant) {
      info.offset = layout.m;
      layout.m += info.tangent;
      layout.one_dim.insert(layout.one_dim.end(), static_cast<std::size_t>(info.tangent),
                            info.tangent == 1);
    }
  }
  for (const double* address : layout.order) {
    BlockInfo& info = layout.blocks[address];
    if (!info.drop && !info.constant) {
      info.offset = layout.m + layout.k;
      layout.k += info.tangent;
    }
  }
}

/// Per-term buffers, reused: a window has thousands of terms.
struct TermBuffers {
  Eigen::VectorXd r;
  std::vector<RowMajorMatrix> J_ambient;
  std::vector<double*> J_ptrs;
  std::vector<Eigen::MatrixXd> J_tangent;
};

/// Linearizes one term at the blocks' values into buffers.r and buffers.J_tangent (loss folded
/// in); false when it cannot be evaluated.
bool linearizeTerm(const MarginalizationTerm& term, const BlockInfo* const* term_info,
                   TermBuffers& buffers) {
  const int rows = term.cost->num_residuals();
  const auto& sizes = term.cost->parameter_block_sizes();
  buffers.r.resize(rows);
  buffers.J_ambient.resize(sizes.size());
  buffers.J_ptrs.resize(sizes.size());
  buffers.J_tangent.resize(sizes.size());
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    buffers.J_ambient[b].resize(rows, sizes[b]);
    buffers.J_ptrs[b] = term_info[b]->constant ? nullptr : buffers.J_ambient[b].data();
  }
  if (!term.cost->Evaluate(term.parameter_blocks.data(), buffers.r.data(),
                           buffers.J_ptrs.data())) {
    return false;
  }
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    if (term_info[b]->constant) {
      buffers.J_tangent[b].resize(rows, 0);
    } else if (term_info[b]->kind == BlockKind::kPose) {
      Eigen::Matrix<double, 7, 6, Eigen::RowMajor> plus;
      PoseManifold().PlusJacobian(term.parameter_blocks[b], plus.data());
      buffers.J_tangent[b].noalias() = buffers.J_ambient[b] * plus;
    } else {
      buffers.J_tangent[b] = buffers.J_ambient[b];
    }
  }
  if (term.loss) applyLoss(*term.loss, buffers.r, buffers.J_tangent);
  return true;
}

/// g += J^T r and the upper triangle of H += J^T J (block rows before block columns).
void addToNormalEquations(const BlockInfo* const* term_info, std::size_t num_blocks,
                          const TermBuffers& buffers, Eigen::MatrixXd& H, Eigen::VectorXd& g) {
  const std::vector<Eigen::MatrixXd>& J_tangent = buffers.J_tangent;
  for (std::size_t a = 0; a < num_blocks; ++a) {
    const BlockInfo& ia = *term_info[a];
    if (ia.constant) continue;
    g.segment(ia.offset, ia.tangent).noalias() += J_tangent[a].transpose() * buffers.r;
    for (std::size_t c = a; c < num_blocks; ++c) {
      const BlockInfo& ic = *term_info[c];
      if (ic.constant) continue;
      const bool upper = ia.offset <= ic.offset;
      const BlockInfo& row = upper ? ia : ic;
      const BlockInfo& col = upper ? ic : ia;
      H.block(row.offset, col.offset, row.tangent, col.tangent).noalias() +=
          J_tangent[upper ? a : c].transpose() * J_tangent[upper ? c : a];
    }
  }
}

/// The prior r(x) = r0 + J (x [-] x0) on the kept blocks from H*, b*.
MarginalizationPrior priorFromSchur(const SchurComplement& schur, double eigenvalue_threshold,
                                    const BlockLayout& layout) {
  const Eigen::MatrixXd& H_star = schur.H;
  const Eigen::VectorXd& b_star = schur.b;
  // H* = P^T L D L^T P (LDLT with pivoting, which copes with the semi-definite H*: the gauge
  // directions have no information) gives J = D^(1/2) L^T P and r0 = D^(-1/2) L^-1 P b*, so that
  // J^T J = H* and J^T r0 = b*. Pivots below the threshold give zero rows.
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(0.5 * (H_star + H_star.transpose()));
  const Eigen::VectorXd D = ldlt.vectorD();
  const Eigen::VectorXd D_sqrt =
      (D.array() > eigenvalue_threshold).select(D.cwiseMax(0.0).cwiseSqrt(), 0.0);
  const Eigen::VectorXd D_inv_sqrt = (D.array() > eigenvalue_threshold)
                                         .select(D.cwiseMax(eigenvalue_threshold)
                                                     .cwiseSqrt()
                                                     .cwiseInverse(),
                                                 0.0);
  const Eigen::PermutationMatrix<Eigen::Dynamic> P(ldlt.transpositionsP());
  const Eigen::MatrixXd L = ldlt.matrixL();
  const Eigen::VectorXd Pb = P * b_star;
  const Eigen::VectorXd Linv_Pb = L.triangularView<Eigen::UnitLower>().solve(Pb);

  MarginalizationPrior prior;
  prior.jacobian = D_sqrt.asDiagonal() * (L.transpose() * P);
  prior.residual = D_inv_sqrt.asDiagonal() * Linv_Pb;
  // Columns of the prior follow the kept blocks' order (offsets were assigned in that order).
  for (const double* address : layout.order) {
    const BlockInfo& info = layout.blocks.at(address);
    if (info.drop || info.constant) continue;
    MarginalizationPrior::Block block;
    block.address = const_cast<double*>(address);
    block.kind = info.kind;
    block.ambient_size = info.ambient;
    block.linearization_point.assign(address, address + info.ambient);
    prior.blocks.push_back(std::move(block));
  }
  return prior;
}

}  // namespace

std::optional<MarginalizationPrior> Marginalizer::marginalize(double eigenvalue_threshold) const {
  BlockLayout layout;
  collectBlocks(terms_, kinds_, constants_, layout);
  assignOffsets(layout);
  if (layout.k == 0) return std::nullopt;

  const int n = layout.m + layout.k;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  TermBuffers buffers;
  std::size_t first_block = 0;  // of the term in term_blocks
  for (const MarginalizationTerm& term : terms_) {
    const std::size_t num_blocks = term.cost->parameter_block_sizes().size();
    const BlockInfo* const* term_info = layout.term_blocks.data() + first_block;
    first_block += num_blocks;
    if (!linearizeTerm(term, term_info, buffers)) return std::nullopt;
    addToNormalEquations(term_info, num_blocks, buffers, H, g);
  }
  H.triangularView<Eigen::StrictlyLower>() = H.transpose();
  const SchurComplement schur = eliminate(H, g, layout.m, eigenvalue_threshold, layout.one_dim);
  return priorFromSchur(schur, eigenvalue_threshold, layout);
}

MarginalizationFactor::MarginalizationFactor(std::shared_ptr<const MarginalizationPrior> prior)
    : prior_(std::move(prior)) {
  for (const auto& block : prior_->blocks)
    mutable_parameter_block_sizes()->push_back(block.ambient_size);
  set_num_residuals(static_cast<int>(prior_->residual.size()));
}

bool MarginalizationFactor::Evaluate(double const* const* parameters, double* residuals,
                                     double** jacobians) const {
  const int rows = num_residuals();
  Eigen::VectorXd dx(prior_->jacobian.cols());
  int offset = 0;
  for (std::size_t b = 0; b < prior_->blocks.size(); ++b) {
    const auto& block = prior_->blocks[b];
    const double* x0 = block.linearization_point.data();
    if (block.kind == BlockKind::kPose) {
      PoseManifold().Minus(parameters[b], x0, dx.data() + offset);
    } else {
      for (int i = 0; i < block.ambient_size; ++i) dx(offset + i) = parameters[b][i] - x0[i];
    }
    offset += tangentSize(block.kind, block.ambient_size);
  }
  Eigen::Map<Eigen::VectorXd>{residuals, rows} = prior_->residual + prior_->jacobian * dx;
  if (jacobians == nullptr) return true;

  offset = 0;
  for (std::size_t b = 0; b < prior_->blocks.size(); ++b) {
    const auto& block = prior_->blocks[b];
    const int t = tangentSize(block.kind, block.ambient_size);
    if (jacobians[b] != nullptr) {
      const Eigen::MatrixXd J_block = prior_->jacobian.middleCols(offset, t);
      Eigen::Map<RowMajorMatrix> J(jacobians[b], rows, block.ambient_size);
      if (block.kind == BlockKind::kPose) {
        // d(x [-] x0)/d(tangent of x) = blockdiag(I, J_r^-1(Log(q0^-1 q))); lift to ambient.
        Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Identity();
        D.bottomRightCorner<3, 3>() = so3::rightJacobianInverse(dx.segment<3>(offset + 3));
        const Eigen::MatrixXd J_tangent = J_block * D;
        const Eigen::Quaterniond q(parameters[b][6], parameters[b][3], parameters[b][4],
                                   parameters[b][5]);
        J.leftCols(3) = J_tangent.leftCols(3);
        J.rightCols(4) =
            J_tangent.rightCols(3) * (4.0 * quaternionPlusJacobian(q.normalized()).transpose());
      } else {
        J = J_block;
      }
    }
    offset += t;
  }
  return true;
}

}  // namespace walkvio::estimator
