#pragma once
// Trajectory alignment p_gt ~= s R p_est + t (Umeyama 1991), as the rpg trajectory evaluation tool
// does it: `posyaw` (4 DoF: yaw about gravity + translation, s = 1), `se3` (s = 1), `sim3`, or
// `none`, estimated from all matched frames or from the first N.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace walkvio::eval {

enum class AlignmentType { kPosYaw, kSe3, kSim3, kNone };

/// "posyaw" | "se3" | "sim3" | "none".
std::optional<AlignmentType> parseAlignmentType(std::string_view name);
std::string toString(AlignmentType type);

/// p_gt = scale * R_gt_est * p_est + t_gt_est; orientations: R_gt_body = R_gt_est * R_est_body.
struct Alignment {
  double scale = 1.0;
  Eigen::Matrix3d R_gt_est = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_gt_est = Eigen::Vector3d::Zero();
};

/// Outcome of an alignment: `ok` false with a reason when the input is degenerate (too few points,
/// all points equal, collinear points for a full rotation, no horizontal extent for yaw).
struct AlignmentResult {
  bool ok = false;
  std::string message;
  Alignment alignment;
};

/// Umeyama: finds s, R, t minimizing sum |model_i - (s R data_i + t)|^2. Columns are points.
/// `yaw_only` restricts R to a rotation about z; `known_scale` fixes s = 1.
AlignmentResult umeyama(const Eigen::Matrix3Xd& model, const Eigen::Matrix3Xd& data,
                        bool known_scale, bool yaw_only);

/// Aligns matched estimate poses to ground truth. `num_frames` = -1 uses all frames, N >= 1 the
/// first N. With N = 1, `posyaw` and `se3` align the first pose (yaw or full rotation from the
/// first orientations, translation from the first positions).
AlignmentResult alignTrajectory(const std::vector<Eigen::Vector3d>& p_est,
                                const std::vector<Eigen::Matrix3d>& R_est,
                                const std::vector<Eigen::Vector3d>& p_gt,
                                const std::vector<Eigen::Matrix3d>& R_gt, AlignmentType type,
                                int num_frames = -1);

}  // namespace walkvio::eval
