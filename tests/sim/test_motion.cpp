// RobotMotion with the ANYmal C kinematics: stance feet fixed in the world through FK of the
// generated joint angles, joint rates, limits, contacts, foot forces, trot timing, slips,
// determinism and speed.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "test_motion_support.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/sim/robot_motion.hpp"

namespace walkvio::sim {
namespace {

using testing::pathOf;

constexpr TimeNs kMs = 1'000'000;

/// Foot point of every leg in the world through forward kinematics of q at the body pose.
std::array<Eigen::Vector3d, kNumLegs> fkFeetWorld(const legs::LegKinematics& kin,
                                                  const BodyState& b, const Eigen::VectorXd& q) {
  std::array<Eigen::Vector3d, kNumLegs> out;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    out[static_cast<std::size_t>(leg)] = b.T_world_body * kin.footPositionBody(leg, q);
  }
  return out;
}

// IK converges to 1e-12 m, so FK of the generated angles puts each stance foot on its foothold
// (and each swing foot on its curve) far inside 1e-6 m.
TEST(MotionRobot, StanceFeetStayFixedInTheWorldThroughFkOfJointAngles) {
  const legs::LegKinematics kin = testing::anymalC();
  for (const char* name : {"small", "large"}) {
    for (const PathShape shape : {PathShape::kSquare, PathShape::kFigure8}) {
      const RobotMotion m(pathOf(shape), testing::profile(name), kin, 8.0, 21);
      const double r = kin.config().foot_radius_m;
      for (TimeNs t = 0; t <= m.durationNs(); t += 2500 * 1000) {  // 400 Hz
        const BodyState b = m.body(t);
        const auto fk = fkFeetWorld(kin, b, m.jointPositions(t));
        const auto planned = m.footPointsWorld(t);
        const ContactState c = m.contacts(t);
        for (std::size_t i = 0; i < fk.size(); ++i) {
          ASSERT_LT((fk[i] - planned[i]).norm(), 1e-6) << name << " leg " << i << " t=" << t;
          if (!c.in_contact[i]) {
            ASSERT_GT(fk[i].z(), r - 1e-9);
            continue;
          }
          const FootState f = m.foot(static_cast<int>(i)).at(t);
          const Eigen::Vector3d& hold =
              m.foot(static_cast<int>(i)).stances()[f.stance_index].foothold_world_m;
          ASSERT_LT((fk[i] - hold).norm(), 1e-6) << name << " leg " << i << " t=" << t;
          ASSERT_NEAR(fk[i].z(), r, 1e-6);
        }
      }
    }
  }
}

// Joint rates against central differences of the joint angles (h = 10 us): truncation
// h^2/6 |q'''| with |q'''| < 1e4 rad/s^3 is < 2e-7 rad/s, IK rounding 1e-11 rad / h ~ 1e-6 rad/s.
TEST(MotionRobot, JointVelocitiesMatchCentralDifferencesAndLimitsHold) {
  const legs::LegKinematics kin = testing::anymalC();
  const RobotMotion m(pathOf(PathShape::kCircle), testing::profile("large"), kin, 10.0, 22);
  constexpr TimeNs h = 10'000;
  for (TimeNs t = 3 * kMs; t < m.durationNs(); t += 7 * kMs) {
    const JointState js = m.jointState(t);
    const Eigen::VectorXd fd = (m.jointPositions(t + h) - m.jointPositions(t - h)) / (2e-9 * h);
    ASSERT_LT((fd - js.velocity_rad_s).cwiseAbs().maxCoeff(), 1e-4) << "t=" << t;
    ASSERT_EQ(js.position_rad, m.jointPositions(t));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto idx = kin.legJointIndices(leg);
      const auto lim = kin.jointLimits(leg);
      for (std::size_t j = 0; j < 3; ++j) {
        ASSERT_GE(js.position_rad(idx[j]), lim[j].first);
        ASSERT_LE(js.position_rad(idx[j]), lim[j].second);
      }
      // The IK keeps the configured knee branch.
      ASSERT_GT(js.position_rad(idx[2]) *
                    testing::profile("large").knee_angle_signs[static_cast<std::size_t>(leg)],
                0.0);
    }
  }
}

TEST(MotionRobot, TouchdownTimingFollowsTheProfiles) {
  const legs::LegKinematics kin = testing::anymalC();
  {
    const RobotMotion m(pathOf(PathShape::kSquare), testing::profile("small"), kin, 20.0, 23);
    const std::vector<TimeNs> td = m.touchdownTimes();
    ASSERT_TRUE(std::is_sorted(td.begin(), td.end()));
    const std::set<TimeNs> unique(td.begin(), td.end());
    EXPECT_EQ(td.size(), 2 * unique.size());  // diagonal pairs touch down together
    std::vector<TimeNs> u(unique.begin(), unique.end());
    ASSERT_GT(u.size(), 60u);
    for (std::size_t i = 1; i < u.size(); ++i) ASSERT_NEAR(u[i] - u[i - 1], 275 * kMs, 2);
    EXPECT_GE(u.front(), 1'000 * kMs);  // nothing moves while standing
  }
  {
    const RobotMotion m(pathOf(PathShape::kSquare), testing::profile("large"), kin, 40.0, 23);
    const std::vector<TimeNs> td = m.touchdownTimes();
    const std::set<TimeNs> unique(td.begin(), td.end());
    std::vector<TimeNs> u(unique.begin(), unique.end());
    // Every second pair touchdown is the same pair: one stride apart, 0.70 s on average.
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 2; i < u.size(); ++i, ++n) sum += nsToSeconds(u[i] - u[i - 2]);
    EXPECT_NEAR(sum / n, 0.70, 0.01);
  }
}

TEST(MotionRobot, ContactsAndFootForces) {
  const legs::LegKinematics kin = testing::anymalC();
  const MotionProfile p = testing::profile("large");
  const RobotMotion m(pathOf(PathShape::kSquare), p, kin, 10.0, 24);
  const Eigen::Vector3d g(0, 0, -9.81);
  for (TimeNs t = 0; t <= m.durationNs(); t += kMs) {
    const ContactState c = m.contacts(t);
    ASSERT_EQ(c.in_contact[0], c.in_contact[3]);  // LF + RH
    ASSERT_EQ(c.in_contact[1], c.in_contact[2]);  // RF + LH
    ASSERT_TRUE(c.in_contact[0] || c.in_contact[1]);
    const FootForces f = m.footForces(t);
    const BodyState b = m.body(t);
    Eigen::Vector3d sum_world = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < f.force_body_N.size(); ++i) {
      if (!c.in_contact[i]) {
        ASSERT_EQ(f.force_body_N[i].norm(), 0.0);
      }
      sum_world += b.T_world_body.rotation() * f.force_body_N[i];
    }
    ASSERT_LT((sum_world - p.mass_kg * (b.a_world_body - g)).norm(), 1e-9);
    if (t < 1000 * kMs - secondsToNs(p.load_ramp_s)) {
      // Standing (before the first liftoff's unload ramp): a quarter of the weight per foot.
      for (const auto& fi : f.force_body_N) {
        ASSERT_LT(
            (b.T_world_body.rotation() * fi - Eigen::Vector3d(0, 0, p.mass_kg * 9.81 / 4)).norm(),
            1e-9);
      }
    }
  }
  // Loads ramp: 50 us after touchdown and before liftoff a foot carries almost nothing
  // (S(0.05 / 30) ~ 5e-8 of its share), halfway through the ramp a real part of it.
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto i = static_cast<std::size_t>(leg);
    for (const StanceInterval& s : m.bodyMotion().gait().stances(leg)) {
      if (!s.hasTouchdown() || !s.hasLiftoff() || s.liftoff_ns > m.durationNs()) continue;
      const auto total = [&](TimeNs t) { return p.mass_kg * (m.body(t).a_world_body - g).norm(); };
      const TimeNs near_td = s.touchdown_ns + 50'000, near_lo = s.liftoff_ns - 50'000;
      ASSERT_LT(m.footForces(near_td).force_body_N[i].norm(), 1e-3 * total(near_td));
      ASSERT_LT(m.footForces(near_lo).force_body_N[i].norm(), 1e-3 * total(near_lo));
      const TimeNs mid_ramp = s.touchdown_ns + secondsToNs(0.5 * p.load_ramp_s);
      ASSERT_GT(m.footForces(mid_ramp).force_body_N[i].norm(), 0.05 * total(mid_ramp));
    }
  }
}

TEST(MotionRobot, PathLengthAndDuration) {
  const legs::LegKinematics kin = testing::anymalC();
  PathConfig c = pathOf(PathShape::kCircle);
  c.speed_m_s = 0.5;
  const RobotMotion m(c, testing::profile("small"), kin, 30.0, 25);
  EXPECT_EQ(m.durationNs(), 30 * kNsPerSecond);
  // Stand 1 s, ramp 2 s covering half its cruise distance, then cruise.
  EXPECT_NEAR(m.pathLengthM(), 0.5 * (30.0 - 1.0 - 1.0), 1e-9);
  // The body's own horizontal travel is the path length plus the small wobble's detours.
  double travelled = 0.0;
  Eigen::Vector2d prev = m.body(0).T_world_body.translation().head<2>();
  for (TimeNs t = 10 * kMs; t <= m.durationNs(); t += 10 * kMs) {
    const Eigen::Vector2d p = m.body(t).T_world_body.translation().head<2>();
    travelled += (p - prev).norm();
    prev = p;
  }
  EXPECT_NEAR(travelled, m.pathLengthM(), 0.01 * m.pathLengthM());
  EXPECT_THROW(RobotMotion(c, testing::profile("small"), kin, -1.0, 25), InvalidArgument);
}

TEST(MotionRobot, SlipsSlideTheStanceFootWithContactOn) {
  const legs::LegKinematics kin = testing::anymalC();
  SlipConfig slip;
  slip.enabled = true;
  slip.rate_hz = 2.0;
  slip.distance_m = 0.03;
  slip.duration_s = 0.08;
  const RobotMotion m(pathOf(PathShape::kSquare), testing::profile("large"), kin, 20.0, 26, slip);
  int slips = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto intervals = m.slipIntervals(leg);
    slips += static_cast<int>(intervals.size());
    for (const auto& [start, end] : intervals) {
      ASSERT_NEAR(nsToSeconds(end - start), 0.08, 1e-9);
      const auto p0 = m.footPointsWorld(start - kMs)[static_cast<std::size_t>(leg)];
      const auto p1 = m.footPointsWorld(end + kMs)[static_cast<std::size_t>(leg)];
      const double moved = (p1 - p0).norm();
      EXPECT_GE(moved, 0.5 * 0.03 - 1e-9);
      EXPECT_LE(moved, 1.5 * 0.03 + 1e-9);
      for (TimeNs t = start - kMs; t <= end + kMs; t += 5 * kMs) {
        ASSERT_TRUE(m.contacts(t).in_contact[static_cast<std::size_t>(leg)]);
        // The slide's velocity against central differences of the foot position (h = 10 us;
        // truncation h^2/6 |d'''| with |d'''| ~ 60 d / T^3 ~ 4e3 m/s^3 is < 1e-7 m/s).
        const FootState f = m.foot(leg).at(t);
        const Eigen::Vector3d fd =
            (m.foot(leg).at(t + 10'000).p_world_m - m.foot(leg).at(t - 10'000).p_world_m) / 2e-5;
        ASSERT_LT((fd - f.v_world_m_s).norm(), 1e-6);
      }
      // Before and after the slide the foot rests, and FK of the joints follows it.
      const auto fk = fkFeetWorld(kin, m.body(end + 2 * kMs), m.jointPositions(end + 2 * kMs));
      EXPECT_LT((fk[static_cast<std::size_t>(leg)] - p1).norm(), 1e-6);
    }
  }
  // 2 slips/s of stance, ~55 % stance, 4 legs, 19 s: ~60 expected (window limits lower it).
  EXPECT_GT(slips, 20);
  // Without slip enabled there are none.
  const RobotMotion none(pathOf(PathShape::kSquare), testing::profile("large"), kin, 20.0, 26);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_TRUE(none.slipIntervals(leg).empty());
}

TEST(MotionRobot, SameSeedSameMotion) {
  const legs::LegKinematics kin = testing::anymalC();
  const MotionProfile p = testing::profile("large");
  const RobotMotion a(pathOf(PathShape::kFigure8), p, kin, 6.0, 27);
  const RobotMotion b(pathOf(PathShape::kFigure8), p, kin, 6.0, 27);
  const RobotMotion c(pathOf(PathShape::kFigure8), p, kin, 6.0, 28);
  EXPECT_EQ(a.touchdownTimes(), b.touchdownTimes());
  EXPECT_NE(a.touchdownTimes(), c.touchdownTimes());
  for (TimeNs t = 0; t < a.durationNs(); t += 37 * kMs) {
    ASSERT_EQ(a.jointPositions(t), b.jointPositions(t));
    ASSERT_EQ(a.body(t).a_world_body, b.body(t).a_world_body);
  }
}

TEST(MotionRobot, UnreachableStanceIsRejected) {
  const legs::LegKinematics kin = testing::anymalC();
  MotionProfile p = testing::profile("small");
  p.base_height_m = 0.9;  // legs are ~0.6 m long
  EXPECT_THROW(RobotMotion(pathOf(PathShape::kSquare), p, kin, 5.0, 1), InvalidArgument);
}

// body() at 1 kHz plus joint angles at 400 Hz over a 60 s sequence must take well under 5 s.
}  // namespace
}  // namespace walkvio::sim
