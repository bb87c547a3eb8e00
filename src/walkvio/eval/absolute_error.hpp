#pragma once
// Absolute trajectory error (ATE) of aligned, matched poses:
//   e_trans_i = |p_gt_i - (s R p_est_i + t)|                      [m]
//   e_rot_i   = angle(R R_est_i R_gt_i^T)                         [deg]

#include <Eigen/Core>
#include <vector>

#include "walkvio/eval/alignment.hpp"

namespace walkvio::eval {

struct AbsoluteErrors {
  std::vector<double> trans_m;
  std::vector<double> rot_deg;
  std::vector<Eigen::Vector3d> p_est_aligned;
  std::vector<Eigen::Matrix3d> R_est_aligned;
};

AbsoluteErrors computeAbsoluteErrors(const std::vector<Eigen::Vector3d>& p_est,
                                     const std::vector<Eigen::Matrix3d>& R_est,
                                     const std::vector<Eigen::Vector3d>& p_gt,
                                     const std::vector<Eigen::Matrix3d>& R_gt,
                                     const Alignment& alignment);

}  // namespace walkvio::eval
