// Body motion: exact derivatives (central differences, RK4 re-integration), rest, C2 continuity,
// small vs large wobble and shocks, bounds.

#include <gtest/gtest.h>

#include <cmath>

#include "test_motion_support.hpp"
#include "walkvio/core/math.hpp"
#include "walkvio/core/so3.hpp"
#include "walkvio/sim/body_motion.hpp"

namespace walkvio::sim {
namespace {

constexpr double kDeg = kPi / 180.0;

Se3 anymalBaseBody() {
  return odometry::loadRobotConfig(testing::sourcePath("config/robots/anymal_c.yaml"))
      .T_body_base.inverse();
}

BodyMotion makeBody(const std::string& profile, PathShape shape, double end_s, std::uint64_t seed,
                    const MotionProfile* override_profile = nullptr) {
  PathConfig path;
  path.shape = shape;
  return BodyMotion(path, override_profile ? *override_profile : testing::profile(profile),
                    anymalBaseBody(), end_s, seed);
}

// v, a and omega against central differences of the pose (h = 1e-5 s) and of v (h = 2e-6 s).
// Truncation errors are h^2/6 times the next derivative: jerk ~1e4 m/s^3 and snap up to ~1e7
// m/s^4 at a shock's onset give 2e-7 m/s and 7e-6 m/s^2; rounding adds eps |v| / h ~ 1e-10.
// Tolerances: 1e-6 m/s, 1e-4 m/s^2, 1e-6 rad/s.
TEST(MotionBody, DerivativesMatchCentralDifferences) {
  for (const char* name : {"small", "large"}) {
    for (const PathShape shape : {PathShape::kSquare, PathShape::kFigure8}) {
      const BodyMotion body = makeBody(name, shape, 20.0, 1);
      constexpr double h = 1e-5;
      for (double t = 0.2; t < 20.0; t += 0.0213) {
        const BodyState s = body.state(t);
        const BodyState a = body.state(t - h), b = body.state(t + h);
        const Eigen::Vector3d v_fd =
            (b.T_world_body.translation() - a.T_world_body.translation()) / (2 * h);
        ASSERT_LT((v_fd - s.v_world_body).norm(), 1e-6) << name << " t=" << t;
        constexpr double ha = 2e-6;
        const Eigen::Vector3d a_fd =
            (body.state(t + ha).v_world_body - body.state(t - ha).v_world_body) / (2 * ha);
        ASSERT_LT((a_fd - s.a_world_body).norm(), 1e-4) << name << " t=" << t;
        const Eigen::Matrix3d Ra = body.state(t - ha).T_world_body.rotation();
        const Eigen::Matrix3d Rb = body.state(t + ha).T_world_body.rotation();
        const Eigen::Vector3d w_fd = so3::log(Eigen::Matrix3d(Ra.transpose() * Rb)) / (2 * ha);
        ASSERT_LT((w_fd - s.omega_body).norm(), 1e-6) << name << " t=" << t;
      }
    }
  }
}

// Integrating a_world and omega_body with RK4 at 1 kHz from the true initial state reproduces the
// pose to 1 cm over 5 s (measured: < 1 mm for the large profile, whose 28 Hz shocks start with a
// jerk step that RK4 at 1 kHz resolves least well).
TEST(MotionBody, Rk4IntegrationOfAccelerationAndRateReproducesThePose) {
  for (const char* name : {"small", "large"}) {
    const BodyMotion body = makeBody(name, PathShape::kCircle, 30.0, 2);
    for (const double t0 : {0.0, 12.0}) {
      const BodyState s0 = body.state(t0);
      Eigen::Vector3d p = s0.T_world_body.translation(), v = s0.v_world_body;
      Eigen::Quaterniond q = s0.T_world_body.quaternion();
      constexpr double dt = 1e-3;
      const auto qdot = [](const Eigen::Quaterniond& qq, const Eigen::Vector3d& w) {
        const Eigen::Quaterniond d = qq * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
        return Eigen::Vector4d(0.5 * d.coeffs());
      };
      const auto plus = [](const Eigen::Quaterniond& qq, const Eigen::Vector4d& d, double k) {
        return Eigen::Quaterniond(Eigen::Vector4d(qq.coeffs() + k * d));
      };
      for (int i = 0; i < 5000; ++i) {
        const double t = t0 + i * dt;
        const BodyState s1 = body.state(t), s2 = body.state(t + 0.5 * dt), s4 = body.state(t + dt);
        // Position: a depends on time only, so RK4 reduces to Simpson's rule for v and p.
        p += dt * v + dt * dt / 6.0 * (s1.a_world_body + 2.0 * s2.a_world_body);
        v += dt / 6.0 * (s1.a_world_body + 4.0 * s2.a_world_body + s4.a_world_body);
        const Eigen::Vector4d k1 = qdot(q, s1.omega_body);
        const Eigen::Vector4d k2 = qdot(plus(q, k1, 0.5 * dt), s2.omega_body);
        const Eigen::Vector4d k3 = qdot(plus(q, k2, 0.5 * dt), s2.omega_body);
        const Eigen::Vector4d k4 = qdot(plus(q, k3, dt), s4.omega_body);
        q = Eigen::Quaterniond(Eigen::Vector4d(q.coeffs() + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)))
                .normalized();
      }
      const BodyState end = body.state(t0 + 5.0);
      EXPECT_LT((p - end.T_world_body.translation()).norm(), 0.01) << name << " t0=" << t0;
      EXPECT_LT(so3::log(Eigen::Quaterniond(q.conjugate() * end.T_world_body.quaternion())).norm(),
                1e-6);
    }
  }
}

TEST(MotionBody, StandingStillTheAccelerometerReadsGravityAlongBodyUp) {
  const BodyMotion body = makeBody("large", PathShape::kSquare, 10.0, 3);
  for (double t = 0.0; t <= 1.0; t += 0.01) {
    const BodyState s = body.state(t);
    const Eigen::Vector3d f_body =
        s.T_world_body.rotation().transpose() * (s.a_world_body + Eigen::Vector3d(0, 0, 9.81));
    ASSERT_LT((f_body - Eigen::Vector3d(0, 0, 9.81)).norm(), 1e-12) << t;
    ASSERT_LT(s.omega_body.norm(), 1e-12);
    ASSERT_LT(s.v_world_body.norm(), 1e-12);
  }
  // The base stands at base_height: p_base = p_body + R_wb t_body_base.
  const Se3 T_world_base = body.state(0.5).T_world_body * anymalBaseBody().inverse();
  EXPECT_NEAR(T_world_base.translation().z(), testing::profile("large").base_height_m, 1e-12);
  // The path point is the IMU's; the base sits t_base_body behind it (heading +x at the start).
  EXPECT_NEAR(T_world_base.translation().y(), -3.0 - anymalBaseBody().translation().y(), 1e-12);
}

// Acceleration and angular rate are continuous (C2 pose) across stand end, ramp end, touchdowns
// and stride boundaries: over 20 ns they change by less than |jerk| < 5e4 m/s^3 and angular
// acceleration < 50 rad/s^2 allow; a step would be of the order of the shock (m/s^2).
TEST(MotionBody, AccelerationAndRateAreContinuousAtEvents) {
  const BodyMotion body = makeBody("large", PathShape::kSquare, 12.0, 4);
  std::vector<double> events{1.0, 3.0};
  for (const double td : body.gait().pairTouchdownsS()) events.push_back(td);
  for (int k = 0; k < body.gait().numStrides(); ++k) {
    events.push_back(body.gait().strideAt(1.0 + 0.7 * k + 0.35).start_s);
  }
  constexpr double d = 1e-8;
  for (const double t : events) {
    if (t > 12.0) continue;
    const BodyState a = body.state(t - d), b = body.state(t + d);
    ASSERT_LT((a.a_world_body - b.a_world_body).norm(), 1e-3) << t;
    ASSERT_LT((a.omega_body - b.omega_body).norm(), 1e-6) << t;
  }
}

struct Amplitudes {
  double roll_deg, pitch_deg, heave_m, sway_m, max_az;
};

// Peak roll, pitch (relative to the path heading frame), heave, lateral sway and vertical
// acceleration over the cruise [6, 40] s of a square path.
Amplitudes measure(const BodyMotion& body, const Se3& T_base_body) {
  Amplitudes out{0, 0, 0, 0, 0};
  double z_min = 1e9, z_max = -1e9;
  for (double t = 6.0; t < 40.0; t += 0.002) {
    const BodyState s = body.state(t);
    const Eigen::Matrix3d R_world_base =
        s.T_world_body.rotation() * T_base_body.rotation().transpose();
    const Eigen::Vector3d rpy = testing::rollPitchYaw(R_world_base);
    out.roll_deg = std::max(out.roll_deg, std::abs(rpy.x()) / kDeg);
    out.pitch_deg = std::max(out.pitch_deg, std::abs(rpy.y()) / kDeg);
    z_min = std::min(z_min, s.T_world_body.translation().z());
    z_max = std::max(z_max, s.T_world_body.translation().z());
    const PathPose pose = body.pathPose(t);
    const Eigen::Vector2d n(-std::sin(pose.heading_rad), std::cos(pose.heading_rad));
    out.sway_m = std::max(out.sway_m,
                          std::abs(n.dot(s.T_world_body.translation().head<2>() - pose.p_world_m)));
    out.max_az = std::max(out.max_az, std::abs(s.a_world_body.z()));
  }
  out.heave_m = 0.5 * (z_max - z_min);
  return out;
}

TEST(MotionBody, SmallAndLargeWobbleAsSpecified) {
  const Se3 T_base_body = anymalBaseBody();
  const Amplitudes small = measure(makeBody("small", PathShape::kSquare, 40.0, 5), T_base_body);
  const Amplitudes large = measure(makeBody("large", PathShape::kSquare, 40.0, 5), T_base_body);
  // Champ: constant body pose command, little wobble.
  EXPECT_LT(small.roll_deg, 0.5);
  EXPECT_LT(small.pitch_deg, 0.5);
  EXPECT_LT(small.heave_m, 0.004);
  EXPECT_LT(small.sway_m, 0.004);
  EXPECT_LT(small.max_az, 3.0);
  // NMPC: a few degrees, 1-2 cm, touchdown shocks of several m/s^2.
  EXPECT_GT(large.roll_deg, 2.0);
  EXPECT_LT(large.roll_deg, 5.0);
  EXPECT_GT(large.pitch_deg, 1.0);
  EXPECT_LT(large.pitch_deg, 4.0);
  EXPECT_GT(large.heave_m, 0.01);
  EXPECT_LT(large.heave_m, 0.025);
  EXPECT_GT(large.sway_m, 0.01);
  EXPECT_LT(large.sway_m, 0.025);
  EXPECT_GT(large.max_az, 4.0);
  EXPECT_LT(large.max_az, 15.0);
}

// The shock alone (large profile minus the same motion without shocks) rings at the profile's
// frequency and dies out within 0.1 s.
TEST(MotionBody, TouchdownShocksRingAndDecay) {
  MotionProfile quiet = testing::profile("large");
  quiet.shock_accel_m_s2 = 0.0;
  quiet.shock_angular_rate_rad_s = 0.0;
  const BodyMotion with = makeBody("large", PathShape::kCircle, 20.0, 6);
  const BodyMotion without = makeBody("large", PathShape::kCircle, 20.0, 6, &quiet);
  const double f = testing::profile("large").shock_frequency_hz;
  int checked = 0;
  for (const double td : with.gait().pairTouchdownsS()) {
    if (td < 5.0 || td > 15.0) continue;
    double peak = 0.0, late = 0.0;
    int sign_changes = 0;
    double prev = 0.0;
    for (double dt = 0.0005; dt < 0.2; dt += 0.0005) {
      const double az =
          with.state(td + dt).a_world_body.z() - without.state(td + dt).a_world_body.z();
      if (dt < 0.1) peak = std::max(peak, std::abs(az));
      if (dt > 0.1) late = std::max(late, std::abs(az));
      if (dt < 0.1 && prev * az < 0.0) ++sign_changes;
      prev = az;
    }
    EXPECT_GT(peak, 2.0);
    EXPECT_LT(late, 0.1 * peak);
    // Zero crossings in the first 0.1 s: 2 f 0.1 for a ringing at f.
    EXPECT_NEAR(sign_changes, 2.0 * f * 0.1, 2.0);
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(MotionBody, StaysInBoundsAndHeadsAlongThePath) {
  const Se3 T_base_body = anymalBaseBody();
  for (const PathShape shape : {PathShape::kSquare, PathShape::kCircle, PathShape::kFigure8}) {
    const BodyMotion body = makeBody("large", shape, 60.0, 7);
    for (double t = 0.0; t < 60.0; t += 0.01) {
      const BodyState s = body.state(t);
      ASSERT_LE(s.T_world_body.translation().head<2>().cwiseAbs().maxCoeff(), 4.5);
      const Eigen::Matrix3d R_world_base =
          s.T_world_body.rotation() * T_base_body.rotation().transpose();
      const double yaw = testing::rollPitchYaw(R_world_base).z();
      // Heading = path heading + yaw wobble (1 deg, jitter up to 1.3x) + shock cross-coupling.
      ASSERT_LT(std::abs(std::remainder(yaw - body.pathPose(t).heading_rad, 2 * kPi)),
                1.5 * kDeg);
    }
  }
}

TEST(MotionBody, SameSeedSameMotionDifferentSeedDifferentJitter) {
  const BodyMotion a = makeBody("large", PathShape::kSquare, 20.0, 10);
  const BodyMotion b = makeBody("large", PathShape::kSquare, 20.0, 10);
  const BodyMotion c = makeBody("large", PathShape::kSquare, 20.0, 11);
  double max_diff = 0.0;
  for (double t = 0.0; t < 20.0; t += 0.05) {
    const BodyState sa = a.state(t), sb = b.state(t), sc = c.state(t);
    ASSERT_EQ(sa.T_world_body.translation(), sb.T_world_body.translation());
    ASSERT_EQ(sa.a_world_body, sb.a_world_body);
    ASSERT_EQ(sa.omega_body, sb.omega_body);
    max_diff = std::max(max_diff, (sa.a_world_body - sc.a_world_body).norm());
  }
  EXPECT_GT(max_diff, 0.5);
}

}  // namespace
}  // namespace walkvio::sim
