#include "walkvio/eval/absolute_error.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "walkvio/core/math.hpp"
#include "walkvio/core/so3.hpp"

namespace walkvio::eval {

AbsoluteErrors computeAbsoluteErrors(const std::vector<Eigen::Vector3d>& p_est,
                                     const std::vector<Eigen::Matrix3d>& R_est,
                                     const std::vector<Eigen::Vector3d>& p_gt,
                                     const std::vector<Eigen::Matrix3d>& R_gt,
                                     const Alignment& alignment) {
  AbsoluteErrors e;
  const std::size_t n = p_est.size();
  e.trans_m.reserve(n);
  e.rot_deg.reserve(n);
  e.p_est_aligned.reserve(n);
  e.R_est_aligned.reserve(n);
  constexpr double kRadToDeg = 180.0 / kPi;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p =
        alignment.scale * (alignment.R_gt_est * p_est[i]) + alignment.t_gt_est;
    const Eigen::Matrix3d R = alignment.R_gt_est * R_est[i];
    e.p_est_aligned.push_back(p);
    e.R_est_aligned.push_back(R);
    e.trans_m.push_back((p_gt[i] - p).norm());
    e.rot_deg.push_back(so3::log(Eigen::Matrix3d(R * R_gt[i].transpose())).norm() * kRadToDeg);
  }
  return e;
}

}  // namespace walkvio::eval
