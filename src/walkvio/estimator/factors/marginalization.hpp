#pragma once
// Marginalization with the Schur complement (Sibley et al. 2010; as VINS-Fusion's two-way
// marginalization). The factors touching the variables to drop are linearized at the current
// estimate x0 (robust losses folded in with Triggs' correction), stacked into the normal equations
// over the tangent spaces,
//   H = sum J^T J,  b = sum J^T r,   ordered [dropped m | kept k],
// and the dropped block is eliminated:
//   H* = H_kk - H_km H_mm^+ H_mk,   b* = b_k - H_km H_mm^+ b_m.
// H* = V S V^T gives the prior factor on the kept blocks
//   r(x) = r0 + J (x [-] x0),  J = S^(1/2) V^T,  r0 = S^(-1/2) V^T b*
// (eigenvalues below a threshold are dropped: the prior carries no information there).

#include <ceres/cost_function.h>
#include <ceres/loss_function.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

namespace walkvio::estimator {

/// How a parameter block is perturbed: additively, or on the PoseManifold (7 ambient, 6 tangent).
enum class BlockKind { kEuclidean, kPose };

/// One factor to be marginalized: the cost, an optional loss, its parameter blocks (addresses as
/// given to Ceres), and which of them are dropped.
struct MarginalizationTerm {
  std::shared_ptr<const ceres::CostFunction> cost;
  std::shared_ptr<const ceres::LossFunction> loss;  ///< may be null
  std::vector<double*> parameter_blocks;
  std::vector<bool> drop;  ///< one per parameter block
};

/// A linear(ized) Gaussian prior on the kept blocks.
struct MarginalizationPrior {
  struct Block {
    double* address = nullptr;  ///< where the block lived at marginalization time
    BlockKind kind = BlockKind::kEuclidean;
    int ambient_size = 0;
    std::vector<double> linearization_point;  ///< x0 of the block
  };
  std::vector<Block> blocks;
  Eigen::MatrixXd jacobian;  ///< rows x (sum of tangent sizes)
  Eigen::VectorXd residual;  ///< r0
};

int tangentSize(BlockKind kind, int ambient_size);

class Marginalizer {
 public:
  /// Declares a block's kind; undeclared blocks are Euclidean of the size the cost says.
  void setBlockKind(const double* block, BlockKind kind);
  /// A block the window holds constant (extrinsics or td not estimated): its Jacobians are not
  /// evaluated and the prior does not constrain it. It must not be dropped.
  void setBlockConstant(const double* block);
  void addTerm(MarginalizationTerm term);

  /// Linearizes all terms at the blocks' current values and eliminates the dropped blocks.
  /// nullopt if no kept block remains or a cost cannot be evaluated.
  std::optional<MarginalizationPrior> marginalize(double eigenvalue_threshold = 1e-8) const;

 private:
  std::vector<MarginalizationTerm> terms_;
  std::vector<std::pair<const double*, BlockKind>> kinds_;
  std::vector<const double*> constants_;
};

/// The prior as a Ceres cost: parameter blocks are the prior's blocks in order (the caller passes
/// their current addresses, which may differ from the recorded ones after the window shifted).
class MarginalizationFactor final : public ceres::CostFunction {
 public:
  explicit MarginalizationFactor(std::shared_ptr<const MarginalizationPrior> prior);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::shared_ptr<const MarginalizationPrior> prior_;
};

}  // namespace walkvio::estimator
