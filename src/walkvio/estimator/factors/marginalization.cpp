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

void Marginalizer::addTerm(MarginalizationTerm term) { terms_.push_back(std::move(term)); }

namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct BlockInfo {
  BlockKind kind = BlockKind::kEuclidean;
  int ambient = 0;
  int tangent = 0;
  bool drop = false;
  int offset = -1;  ///< in the stacked tangent vector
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

}  // namespace

std::optional<MarginalizationPrior> Marginalizer::marginalize(double eigenvalue_threshold) const {
  std::map<const double*, BlockInfo> blocks;
  std::vector<const double*> order;  // first-seen order, for a deterministic layout
  for (const MarginalizationTerm& term : terms_) {
    const auto& sizes = term.cost->parameter_block_sizes();
    for (std::size_t b = 0; b < term.parameter_blocks.size(); ++b) {
      const double* address = term.parameter_blocks[b];
      auto [it, inserted] = blocks.try_emplace(address);
      if (inserted) {
        order.push_back(address);
        it->second.ambient = sizes[b];
        for (const auto& [ptr, kind] : kinds_) {
          if (ptr == address) it->second.kind = kind;
        }
        it->second.tangent = tangentSize(it->second.kind, sizes[b]);
      }
      if (term.drop[b]) it->second.drop = true;
    }
  }
  int m = 0, k = 0;
  for (const double* address : order) {
    BlockInfo& info = blocks[address];
    if (info.drop) {
      info.offset = m;
      m += info.tangent;
    }
  }
  for (const double* address : order) {
    BlockInfo& info = blocks[address];
    if (!info.drop) {
      info.offset = m + k;
      k += info.tangent;
    }
  }
  if (k == 0) return std::nullopt;

  const int n = m + k;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  for (const MarginalizationTerm& term : terms_) {
    const int rows = term.cost->num_residuals();
    const auto& sizes = term.cost->parameter_block_sizes();
    Eigen::VectorXd r(rows);
    std::vector<RowMajorMatrix> J_ambient;
    std::vector<double*> J_ptrs;
    for (const int size : sizes) J_ambient.emplace_back(rows, size);
    for (auto& J : J_ambient) J_ptrs.push_back(J.data());
    if (!term.cost->Evaluate(term.parameter_blocks.data(), r.data(), J_ptrs.data())) {
      return std::nullopt;
    }
    std::vector<Eigen::MatrixXd> J_tangent;
    for (std::size_t b = 0; b < sizes.size(); ++b) {
      const BlockInfo& info = blocks[term.parameter_blocks[b]];
      if (info.kind == BlockKind::kPose) {
        Eigen::Matrix<double, 7, 6, Eigen::RowMajor> plus;
        PoseManifold().PlusJacobian(term.parameter_blocks[b], plus.data());
        J_tangent.emplace_back(J_ambient[b] * plus);
      } else {
        J_tangent.emplace_back(J_ambient[b]);
      }
    }
    if (term.loss) applyLoss(*term.loss, r, J_tangent);
    for (std::size_t a = 0; a < sizes.size(); ++a) {
      const BlockInfo& ia = blocks[term.parameter_blocks[a]];
      g.segment(ia.offset, ia.tangent) += J_tangent[a].transpose() * r;
      for (std::size_t c = 0; c < sizes.size(); ++c) {
        const BlockInfo& ic = blocks[term.parameter_blocks[c]];
        H.block(ia.offset, ic.offset, ia.tangent, ic.tangent) +=
            J_tangent[a].transpose() * J_tangent[c];
      }
    }
  }

  // Schur complement with a pseudo-inverse of the (symmetrized) dropped block.
  Eigen::MatrixXd H_star = H.bottomRightCorner(k, k);
  Eigen::VectorXd b_star = g.tail(k);
  if (m > 0) {
    const Eigen::MatrixXd Hmm = 0.5 * (H.topLeftCorner(m, m) + H.topLeftCorner(m, m).transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Hmm);
    const Eigen::VectorXd ev = es.eigenvalues();
    const Eigen::VectorXd ev_inv =
        (ev.array() > eigenvalue_threshold).select(ev.array().inverse(), 0.0);
    const Eigen::MatrixXd Hmm_inv =
        es.eigenvectors() * ev_inv.asDiagonal() * es.eigenvectors().transpose();
    const Eigen::MatrixXd Hkm = H.bottomLeftCorner(k, m);
    H_star -= Hkm * Hmm_inv * Hkm.transpose();
    b_star -= Hkm * Hmm_inv * g.head(m);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (H_star + H_star.transpose()));
  const Eigen::VectorXd S = es.eigenvalues();
  const Eigen::VectorXd S_keep = (S.array() > eigenvalue_threshold).select(S, 0.0);
  const Eigen::VectorXd S_sqrt = S_keep.cwiseSqrt();
  const Eigen::VectorXd S_inv_sqrt =
      (S.array() > eigenvalue_threshold).select(S_keep.cwiseSqrt().cwiseInverse(), 0.0);

  MarginalizationPrior prior;
  prior.jacobian = S_sqrt.asDiagonal() * es.eigenvectors().transpose();
  prior.residual = S_inv_sqrt.asDiagonal() * es.eigenvectors().transpose() * b_star;
  for (const double* address : order) {
    const BlockInfo& info = blocks[address];
    if (info.drop) continue;
    MarginalizationPrior::Block block;
    block.address = const_cast<double*>(address);
    block.kind = info.kind;
    block.ambient_size = info.ambient;
    block.linearization_point.assign(address, address + info.ambient);
    prior.blocks.push_back(std::move(block));
  }
  // Columns of the prior follow the kept blocks' order (offsets were assigned in that order).
  return prior;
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
