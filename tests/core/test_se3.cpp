#include <gtest/gtest.h>

#include "walkvio/core/se3.hpp"
#include "walkvio/core/so3.hpp"

namespace walkvio {
namespace {

TEST(Se3, ComposeInverseAndActOnPoints) {
  const Se3 T_a_b(so3::expQuat(Eigen::Vector3d(0.1, 0.2, -0.3)), Eigen::Vector3d(1.0, 2.0, 3.0));
  const Se3 T_b_c(so3::expQuat(Eigen::Vector3d(-0.4, 0.0, 0.2)), Eigen::Vector3d(-1.0, 0.5, 0.0));
  const Eigen::Vector3d p_c(0.3, -0.7, 2.0);
  EXPECT_LT(((T_a_b * T_b_c) * p_c - T_a_b * (T_b_c * p_c)).norm(), 1e-14);
  EXPECT_LT(((T_a_b * T_a_b.inverse()).matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-14);
  EXPECT_LT((Se3::fromMatrix(T_a_b.matrix()).matrix() - T_a_b.matrix()).norm(), 1e-14);
  EXPECT_LT(((T_a_b * T_b_c).matrix() - T_a_b.matrix() * T_b_c.matrix()).norm(), 1e-14);
}

}  // namespace
}  // namespace walkvio
