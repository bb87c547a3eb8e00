// Continuous, revolute about a skew axis, prismatic and fixed joints with rotated origins: FK
// against an independent composition of the URDF transforms, the Jacobian against central
// differences, and the limits each joint type reports.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "legs/robot_configs.hpp"
#include "support/fixtures.hpp"
#include "walkvio/legs/leg_kinematics.hpp"

namespace walkvio::legs {
namespace {

struct Origin {
  Eigen::Vector3d xyz;
  Eigen::Vector3d rpy;
};

// One leg: base -(continuous, z)-> A -(revolute, skew axis)-> B -(prismatic, -z)-> C -(fixed)->
// FOOT.
const Origin kHip{{0.3, 0.1, 0.05}, {0.2, -0.1, 0.4}};
const Origin kThigh{{0.05, 0.08, -0.02}, {-0.3, 0.25, 0.1}};
const Origin kShank{{0.0, 0.02, -0.25}, {0.1, 0.0, -0.2}};
const Origin kFoot{{0.01, -0.02, -0.1}, {0.5, 0.3, -0.4}};
const Eigen::Vector3d kThighAxis = Eigen::Vector3d(1, 1, 0.2).normalized();

std::string str(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(17);
  out << v.x() << " " << v.y() << " " << v.z();
  return out.str();
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const Origin& o, const std::string& extra) {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin xyz=\"" + str(o.xyz) + "\" rpy=\"" +
         str(o.rpy) + "\"/>" + extra + "</joint>\n";
}

std::string writeUrdf() {
  std::string xml = "<robot name=\"joint_types\"><link name=\"base\"/>\n";
  for (const std::string& leg : legNames()) {
    for (const char* link : {"_A", "_B", "_C", "_FOOT"})
      xml += "<link name=\"" + leg + link + "\"/>";
    xml += joint(leg + "_HAA", "continuous", "base", leg + "_A", kHip, "<axis xyz=\"0 0 1\"/>");
    xml += joint(leg + "_HFE", "revolute", leg + "_A", leg + "_B", kThigh,
                 "<axis xyz=\"" + str(kThighAxis) +
                     "\"/><limit lower=\"-1.5\" upper=\"2\" effort=\"1\" velocity=\"1\"/>");
    xml += joint(leg + "_KFE", "prismatic", leg + "_B", leg + "_C", kShank,
                 "<axis xyz=\"0 0 -2\"/><limit lower=\"-0.1\" upper=\"0.2\" effort=\"1\" "
                 "velocity=\"1\"/>");
    xml += joint(leg + "_TO_FOOT", "fixed", leg + "_C", leg + "_FOOT", kFoot, "");
  }
  xml += "</robot>\n";
  const auto path = walkvio::testing::makeTempDir("legs_joint_types") / "joint_types.urdf";
  std::ofstream(path) << xml;
  return path.string();
}

// URDF: T_parent_child = Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Isometry3d originTransform(const Origin& o) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(o.xyz);
  T.rotate(Eigen::AngleAxisd(o.rpy.z(), Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(o.rpy.y(), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(o.rpy.x(), Eigen::Vector3d::UnitX()));
  return T;
}

Eigen::Vector3d expectedFoot(const Eigen::Vector3d& q, const Eigen::Vector3d& foot_point) {
  const Eigen::Isometry3d T =
      originTransform(kHip) * Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitZ()) *
      originTransform(kThigh) * Eigen::AngleAxisd(q(1), kThighAxis) * originTransform(kShank) *
      Eigen::Translation3d(q(2) * Eigen::Vector3d(0, 0, -1)) * originTransform(kFoot);
  return T * foot_point;
}

TEST(JointTypes, ForwardKinematicsComposesUrdfTransforms) {
  const Eigen::Vector3d foot_point(0.01, 0.02, 0.03);
  const LegKinematics lk(walkvio::testing::anymalConfig(writeUrdf(), foot_point));
  std::mt19937 rng(41);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = walkvio::testing::randomJoints(rng, 12, -1.0, 1.0);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto idx = lk.legJointIndices(leg);
      const Eigen::Vector3d q_leg(q(idx[0]), q(idx[1]), q(idx[2]));
      EXPECT_LT((lk.footPositionBody(leg, q) - expectedFoot(q_leg, foot_point)).norm(), 1e-14);
    }
  }
}

TEST(JointTypes, JacobianMatchesCentralDifferences) {
  const LegKinematics lk(
      walkvio::testing::anymalConfig(writeUrdf(), Eigen::Vector3d(0.01, 0.02, 0.03)));
  std::mt19937 rng(42);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = walkvio::testing::randomJoints(rng, 12, -1.0, 1.0);
    const auto idx = lk.legJointIndices(1);
    Eigen::Matrix3d J_num;
    for (int k = 0; k < 3; ++k) {
      Eigen::VectorXd qp = q;
      Eigen::VectorXd qm = q;
      qp(idx[static_cast<std::size_t>(k)]) += h;
      qm(idx[static_cast<std::size_t>(k)]) -= h;
      J_num.col(k) = (lk.footPositionBody(1, qp) - lk.footPositionBody(1, qm)) / (2 * h);
    }
    const Eigen::Matrix3d J = lk.footJacobianBody(1, q);
    EXPECT_LT((J - J_num).norm(), 1e-7 * J.norm());
    // The prismatic column is the unit axis in base: length 1.
    EXPECT_NEAR(J.col(2).norm(), 1.0, 1e-12);
  }
}

TEST(JointTypes, LimitsFollowTheJointType) {
  const LegKinematics lk(walkvio::testing::anymalConfig(writeUrdf()));
  const auto limits = lk.jointLimits(2);
  EXPECT_EQ(limits[0].first, -std::numeric_limits<double>::infinity());  // continuous
  EXPECT_EQ(limits[0].second, std::numeric_limits<double>::infinity());
  EXPECT_EQ(limits[1], (std::pair<double, double>(-1.5, 2.0)));
  EXPECT_EQ(limits[2], (std::pair<double, double>(-0.1, 0.2)));
  // IK through a continuous, a skew revolute and a prismatic joint stays inside the limits.
  const auto idx = lk.legJointIndices(2);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  q(idx[2]) = 0.15;
  const Eigen::Vector3d reachable = lk.footPositionBody(2, q);
  const auto solved = lk.inverseKinematics(2, reachable, Eigen::Vector3d(0.1, 0.1, 0.0));
  ASSERT_TRUE(solved.has_value());
  EXPECT_GE((*solved)(2), -0.1);
  EXPECT_LE((*solved)(2), 0.2);
  q(idx[0]) = (*solved)(0);
  q(idx[1]) = (*solved)(1);
  q(idx[2]) = (*solved)(2);
  EXPECT_LT((lk.footPositionBody(2, q) - reachable).norm(), 1e-10);
}

}  // namespace
}  // namespace walkvio::legs
