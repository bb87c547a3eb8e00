#include <gtest/gtest.h>

#include "walkvio/core/errors.hpp"
#include "walkvio/legs/joint_interpolation.hpp"

namespace walkvio::legs {
namespace {

/// q(t) = c0 + c1 t + c2 t^2 + c3 t^3 per joint (t in s), with its exact velocity.
JointState cubicSample(TimeNs t_ns, bool velocities) {
  const double t = nsToSeconds(t_ns);
  JointState s;
  s.t_ns = t_ns;
  s.position_rad = Eigen::Vector2d(0.3 + 2.0 * t - 1.5 * t * t + 4.0 * t * t * t, -1.0 + 0.5 * t);
  if (velocities) s.velocity_rad_s = Eigen::Vector2d(2.0 - 3.0 * t + 12.0 * t * t, 0.5);
  return s;
}

TEST(JointInterpolation, HermiteIsExactForCubicMotion) {
  const JointState a = cubicSample(10'000'000, true), b = cubicSample(12'500'000, true);
  for (TimeNs t = a.t_ns; t <= b.t_ns; t += 250'000) {
    const Eigen::VectorXd q = interpolateJointPositions(a, b, t);
    EXPECT_LT((q - cubicSample(t, false).position_rad).norm(), 1e-12) << t;
  }
}

TEST(JointInterpolation, LinearWithoutVelocities) {
  const JointState a = cubicSample(0, false), b = cubicSample(2'000'000, false);
  EXPECT_EQ(interpolateJointPositions(a, b, 0), a.position_rad);
  EXPECT_EQ(interpolateJointPositions(a, b, 2'000'000), b.position_rad);
  const Eigen::VectorXd mid = interpolateJointPositions(a, b, 500'000);
  EXPECT_LT((mid - (0.75 * a.position_rad + 0.25 * b.position_rad)).norm(), 1e-15);
}

TEST(JointInterpolation, RejectsBadArguments) {
  const JointState a = cubicSample(0, true), b = cubicSample(1000, true);
  EXPECT_THROW(interpolateJointPositions(b, a, 500), InvalidArgument);
  EXPECT_THROW(interpolateJointPositions(a, b, 1001), InvalidArgument);
  JointState c = b;
  c.position_rad = Eigen::Vector3d::Zero();
  EXPECT_THROW(interpolateJointPositions(a, c, 500), InvalidArgument);
}

}  // namespace
}  // namespace walkvio::legs
