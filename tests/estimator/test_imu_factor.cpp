#include <gtest/gtest.h>

#include "random_states.hpp"
#include "scenario.hpp"
#include "walkvio/estimator/factors/imu_factor.hpp"
#include "walkvio/estimator/jacobian_check.hpp"
#include "walkvio/estimator/manifolds/pose_manifold.hpp"

namespace walkvio::estimator {
namespace {

constexpr TimeNs kMs = 1'000'000;

imu::ImuNoise looseNoise() {
  // Large densities keep sqrt-information O(1..100), so central differences resolve every entry.
  imu::ImuNoise n;
  n.accel_noise_density = 0.2;
  n.gyro_noise_density = 0.05;
  n.accel_random_walk = 0.1;
  n.gyro_random_walk = 0.05;
  return n;
}

imu::Preintegration scenarioPreintegration(const testing::Scenario& s, TimeNs t0, TimeNs t1,
                                           const Eigen::Vector3d& ba, const Eigen::Vector3d& bg,
                                           const imu::ImuNoise& noise) {
  imu::Preintegration pre(s.imu(t0), ba, bg, noise);
  for (TimeNs t = t0 + 5 * kMs; t <= t1; t += 5 * kMs) pre.integrate(s.imu(t));
  return pre;
}

void toParameters(const NavState& s, double* pose, double* speed_bias) {
  poseToParameters(Se3(s.q_world_body, s.p_world_body), pose);
  Eigen::Map<Eigen::Matrix<double, 9, 1>>{speed_bias} << s.v_world_body, s.accel_bias, s.gyro_bias;
}

NavState trueState(const testing::Scenario& s, TimeNs t_ns) {
  const double t = nsToSeconds(t_ns);
  NavState x;
  x.p_world_body = s.p(t);
  x.q_world_body = Eigen::Quaterniond(s.R(t));
  x.v_world_body = s.v(t);
  return x;
}

TEST(ImuFactor, ResidualVanishesAtTheTrueStates) {
  const testing::Scenario s;
  const auto pre = scenarioPreintegration(s, 0, 500 * kMs, Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d::Zero(), looseNoise());
  const Vector15d r = imuResidual(pre, s.g_world, trueState(s, 0), trueState(s, 500 * kMs));
  EXPECT_LT(r.norm(), 1e-4);
}

TEST(ImuFactor, JacobiansEqualCentralDifferencesOnTheManifold) {
  const testing::Scenario s;
  testing::RandomStates rs(17);
  const PoseManifold pose_manifold;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d ba0 = rs.vector(0.1), bg0 = rs.vector(0.01);
    const auto pre = scenarioPreintegration(s, 0, 400 * kMs, ba0, bg0, looseNoise());
    // Perturbed states: residual O(0.1 .. 1), biases away from the linearization point.
    NavState si = trueState(s, 0), sj = trueState(s, 400 * kMs);
    for (NavState* x : {&si, &sj}) {
      x->p_world_body += rs.vector(0.2);
      x->q_world_body = x->q_world_body * rs.rotation(0.2);
      x->v_world_body += rs.vector(0.2);
      x->accel_bias = ba0 + rs.vector(0.05);
      x->gyro_bias = bg0 + rs.vector(0.02);
    }
    double pose_i[7], sb_i[9], pose_j[7], sb_j[9];
    toParameters(si, pose_i, sb_i);
    toParameters(sj, pose_j, sb_j);
    const ImuFactor factor(pre, s.g_world);
    const JacobianCheckResult check = checkJacobians(
        factor, {pose_i, sb_i, pose_j, sb_j}, {&pose_manifold, nullptr, &pose_manifold, nullptr});
    EXPECT_TRUE(check.ok) << check.failures.size() << " failures, first: "
                          << (check.failures.empty() ? "" : check.failures.front());
  }
}

/// The IMU factor with one Jacobian entry broken on purpose.
class BrokenImuFactor final : public ceres::SizedCostFunction<15, 7, 9, 7, 9> {
 public:
  explicit BrokenImuFactor(const ImuFactor& good) : good_(good) {}
  bool Evaluate(double const* const* p, double* r, double** J) const override {
    if (!good_.Evaluate(p, r, J)) return false;
    if (J != nullptr && J[1] != nullptr) J[1][3 * 9 + 6] += 0.05;  // d r_theta_x / d b_g,x
    return true;
  }

 private:
  const ImuFactor& good_;
};

TEST(ImuFactor, TheCheckFailsWhenAJacobianIsWrong) {
  const testing::Scenario s;
  const auto pre = scenarioPreintegration(s, 0, 400 * kMs, Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d::Zero(), looseNoise());
  double pose_i[7], sb_i[9], pose_j[7], sb_j[9];
  toParameters(trueState(s, 0), pose_i, sb_i);
  toParameters(trueState(s, 400 * kMs), pose_j, sb_j);
  const ImuFactor good(pre, s.g_world);
  const BrokenImuFactor broken(good);
  const PoseManifold m;
  EXPECT_TRUE(checkJacobians(good, {pose_i, sb_i, pose_j, sb_j}, {&m, nullptr, &m, nullptr}).ok);
  const JacobianCheckResult check =
      checkJacobians(broken, {pose_i, sb_i, pose_j, sb_j}, {&m, nullptr, &m, nullptr});
  EXPECT_FALSE(check.ok);
  ASSERT_EQ(check.failures.size(), 1U);
  EXPECT_NE(check.failures[0].find("block 1, residual 3, tangent 6"), std::string::npos)
      << check.failures[0];
}

}  // namespace
}  // namespace walkvio::estimator
