#include "walkvio/eval/alignment.hpp"

#include <Eigen/SVD>
#include <cmath>

#include "walkvio/core/so3.hpp"

namespace walkvio::eval {

std::optional<AlignmentType> parseAlignmentType(std::string_view name) {
  if (name == "posyaw") return AlignmentType::kPosYaw;
  if (name == "se3") return AlignmentType::kSe3;
  if (name == "sim3") return AlignmentType::kSim3;
  if (name == "none") return AlignmentType::kNone;
  return std::nullopt;
}

std::string toString(AlignmentType type) {
  switch (type) {
    case AlignmentType::kPosYaw:
      return "posyaw";
    case AlignmentType::kSe3:
      return "se3";
    case AlignmentType::kSim3:
      return "sim3";
    case AlignmentType::kNone:
      return "none";
  }
  return "unknown";
}

namespace {

AlignmentResult failure(std::string message) {
  AlignmentResult r;
  r.ok = false;
  r.message = std::move(message);
  return r;
}

}  // namespace

AlignmentResult umeyama(const Eigen::Matrix3Xd& model, const Eigen::Matrix3Xd& data,
                        bool known_scale, bool yaw_only) {
  const Eigen::Index n = model.cols();
  if (n == 0 || data.cols() != n) return failure("umeyama: need the same number (>= 1) of points");
  if (!model.allFinite() || !data.allFinite()) return failure("umeyama: non-finite points");

  const Eigen::Vector3d mu_model = model.rowwise().mean();
  const Eigen::Vector3d mu_data = data.rowwise().mean();
  const Eigen::Matrix3Xd model_c = model.colwise() - mu_model;
  const Eigen::Matrix3Xd data_c = data.colwise() - mu_data;
  const double inv_n = 1.0 / static_cast<double>(n);
  // Cross-covariance C = 1/n sum (m_i - mu_m)(d_i - mu_d)^T and the data variance sigma^2.
  const Eigen::Matrix3d C = inv_n * model_c * data_c.transpose();
  const double sigma2 = inv_n * data_c.squaredNorm();

  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d D = svd.singularValues();
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;

  AlignmentResult result;
  Alignment& a = result.alignment;
  if (yaw_only) {
    // Maximize trace(Rz(theta) * sum d_i m_i^T) = cos(theta) B + sin(theta) A.
    const Eigen::Matrix3d rot_C = data_c * model_c.transpose();
    const double A = rot_C(0, 1) - rot_C(1, 0);
    const double B = rot_C(0, 0) + rot_C(1, 1);
    if (std::hypot(A, B) <= 1e-12 * std::max(1.0, rot_C.norm())) {
      return failure("umeyama: no horizontal extent, yaw is undetermined");
    }
    a.R_gt_est = so3::rotZ(std::atan2(A, B));
  } else {
    if (n < 3 || D(1) <= 1e-12 * std::max(1.0, D(0))) {
      return failure("umeyama: points are collinear or coincident, rotation is undetermined");
    }
    a.R_gt_est = svd.matrixU() * S * svd.matrixV().transpose();
  }
  if (known_scale) {
    a.scale = 1.0;
  } else {
    if (sigma2 <= 0.0) return failure("umeyama: all points coincide, scale is undetermined");
    a.scale = (D.asDiagonal() * S).trace() / sigma2;
  }
  a.t_gt_est = mu_model - a.scale * a.R_gt_est * mu_data;
  result.ok = true;
  return result;
}

AlignmentResult alignTrajectory(const std::vector<Eigen::Vector3d>& p_est,
                                const std::vector<Eigen::Matrix3d>& R_est,
                                const std::vector<Eigen::Vector3d>& p_gt,
                                const std::vector<Eigen::Matrix3d>& R_gt, AlignmentType type,
                                int num_frames) {
  const std::size_t n_total = p_est.size();
  if (n_total == 0 || p_gt.size() != n_total || R_est.size() != n_total || R_gt.size() != n_total) {
    return failure("align: need matched, non-empty estimate and ground truth");
  }
  if (type == AlignmentType::kNone) {
    AlignmentResult r;
    r.ok = true;
    return r;
  }
  if (num_frames == 0 || num_frames < -1) return failure("align: num_frames must be -1 or >= 1");
  const std::size_t n = num_frames < 0
                            ? n_total
                            : std::min<std::size_t>(n_total, static_cast<std::size_t>(num_frames));

  if (n == 1 && type != AlignmentType::kSim3) {
    // Single-pose alignment: rotate so the first orientations agree (yaw only for posyaw).
    AlignmentResult r;
    r.ok = true;
    const Eigen::Matrix3d R = R_gt[0] * R_est[0].transpose();
    if (type == AlignmentType::kPosYaw) {
      // Yaw maximizing trace(Rz(theta) R^T), i.e. the yaw closest to R.
      const double A = R(1, 0) - R(0, 1);
      const double B = R(0, 0) + R(1, 1);
      r.alignment.R_gt_est = so3::rotZ(std::atan2(A, B));
    } else {
      r.alignment.R_gt_est = R;
    }
    r.alignment.t_gt_est = p_gt[0] - r.alignment.R_gt_est * p_est[0];
    return r;
  }
  if (type == AlignmentType::kSim3 && n < 2) return failure("align: sim3 needs >= 2 frames");

  Eigen::Matrix3Xd model(3, static_cast<Eigen::Index>(n));
  Eigen::Matrix3Xd data(3, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    model.col(static_cast<Eigen::Index>(i)) = p_gt[i];
    data.col(static_cast<Eigen::Index>(i)) = p_est[i];
  }
  return umeyama(model, data, /*known_scale=*/type != AlignmentType::kSim3,
                 /*yaw_only=*/type == AlignmentType::kPosYaw);
}

}  // namespace walkvio::eval
