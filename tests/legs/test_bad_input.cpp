// Bad URDFs, bad configs and bad call arguments throw errors that name the file or key.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "legs/robot_configs.hpp"
#include "support/fixtures.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/legs/leg_kinematics.hpp"

namespace walkvio::legs {
namespace {

using testing::anymalConfig;
using testing::modelsDir;

std::string anymalC() { return (modelsDir() / "anymal_c.urdf").string(); }

std::string writeFile(const std::string& test, const std::string& name, const std::string& text) {
  const auto path = testing::makeTempDir(test) / name;
  std::ofstream(path) << text;
  return path.string();
}

/// Runs f, expects an exception of type E whose message contains every string of `parts`.
template <typename E, typename F>
void expectThrowNaming(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const E& e) {
    const std::string what = e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(what.find(part), std::string::npos) << "'" << what << "' lacks '" << part << "'";
    }
  }
}

TEST(BadInput, MissingUrdfFileNamesIt) {
  const std::string path = "/nonexistent/walkvio/robot.urdf";
  expectThrowNaming<ParseError>([&] { LegKinematics lk(anymalConfig(path)); }, {path});
}

TEST(BadInput, MalformedXmlNamesTheFile) {
  const std::string path = writeFile("legs_bad_xml", "broken.urdf",
                                     "<robot name=\"r\"><link name=\"base\"/><joint name=");
  expectThrowNaming<ParseError>([&] { LegKinematics lk(anymalConfig(path)); }, {path});
}

TEST(BadInput, InvalidUrdfStructureNamesTheFile) {
  // Well-formed XML, but the joint's child link does not exist.
  const std::string path = writeFile(
      "legs_bad_structure", "dangling.urdf",
      "<robot name=\"r\"><link name=\"base\"/>"
      "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"missing\"/>"
      "<axis xyz=\"1 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
      "</joint></robot>");
  expectThrowNaming<ParseError>([&] { LegKinematics lk(anymalConfig(path)); }, {path});
}

TEST(BadInput, NotAUrdfNamesTheFile) {
  const std::string path = writeFile("legs_not_urdf", "empty.urdf", "");
  expectThrowNaming<ParseError>([&] { LegKinematics lk(anymalConfig(path)); }, {path});
}

TEST(BadInput, UnknownFootLinkNamesTheKey) {
  RobotConfig config = anymalConfig(anymalC());
  config.legs[2].foot_link = "LH_TOE";
  expectThrowNaming<ConfigError>([&] { LegKinematics lk(config); },
                                 {anymalC(), "legs.LH.foot_link", "LH_TOE"});
}

TEST(BadInput, UnknownLegJointNamesTheKey) {
  RobotConfig config = anymalConfig(anymalC());
  config.legs[1].joints[1] = "RF_XYZ";
  expectThrowNaming<ConfigError>([&] { LegKinematics lk(config); }, {"legs.RF.joints", "RF_XYZ"});
}

TEST(BadInput, UnknownJointInJointOrderNamesTheKey) {
  RobotConfig config = anymalConfig(anymalC());
  config.joint_order[4] = "RF_HIP_PITCH";
  expectThrowNaming<ConfigError>([&] { LegKinematics lk(config); },
                                 {"joint_order[4]", "RF_HIP_PITCH"});
}

TEST(BadInput, FixedJointInJointOrderIsRefused) {
  RobotConfig config = anymalConfig(anymalC());
  config.joint_order.push_back("imu_joint");
  expectThrowNaming<ConfigError>([&] { LegKinematics lk(config); }, {"joint_order[12]"});
}

TEST(BadInput, DuplicateJointInJointOrderIsRefused) {
  RobotConfig config = anymalConfig(anymalC());
  config.joint_order[1] = "LF_HAA";
  expectThrowNaming<ConfigError>([&] { LegKinematics lk(config); }, {"joint_order[1]", "twice"});
}

TEST(BadInput, UnknownBaseLinkNamesTheKey) {
  RobotConfig config = anymalConfig(anymalC());
  config.base_link = "trunk";
  expectThrowNaming<ConfigError>([&] { LegKinematics lk(config); }, {"base_link", "trunk"});
}

TEST(BadInput, LegJointsNotOnTheFootChainAreRefused) {
  // LF's joints with RF's foot: the chain base -> RF_FOOT moves RF joints.
  RobotConfig config = anymalConfig(anymalC());
  config.legs[0].foot_link = "RF_FOOT";
  expectThrowNaming<ConfigError>([&] { LegKinematics lk(config); }, {"legs.LF.joints", "RF_HAA"});
}

TEST(BadInput, LegWithTwoJointsIsRefused) {
  RobotConfig config = anymalConfig(anymalC());
  config.legs[3].joints.pop_back();
  expectThrowNaming<ConfigError>([&] { LegKinematics lk(config); }, {"legs.RH.joints"});
}

TEST(BadInput, FootLinkAboveBaseLinkIsRefused) {
  RobotConfig config = anymalConfig(anymalC());
  config.base_link = "imu_link";
  expectThrowNaming<ConfigError>([&] { LegKinematics lk(config); },
                                 {"legs.LF.foot_link", "imu_link"});
}

TEST(BadInput, WrongJointVectorSizeThrows) {
  const LegKinematics lk(anymalConfig(anymalC()));
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(11);
  expectThrowNaming<InvalidArgument>([&] { lk.footPositionBody(0, q); }, {"11", "joint_order"});
  EXPECT_THROW(lk.footJacobianBody(0, q), InvalidArgument);
  EXPECT_THROW(lk.footCovarianceBody(0, q, 0.01, 0.01), InvalidArgument);
  EXPECT_THROW(lk.linkPoseInBase("LF_FOOT", q), InvalidArgument);
}

TEST(BadInput, BadLegIndexAndUnknownLinkThrow) {
  const LegKinematics lk(anymalConfig(anymalC()));
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  EXPECT_THROW(lk.footPositionBody(4, q), InvalidArgument);
  EXPECT_THROW(lk.footPositionBody(-1, q), InvalidArgument);
  EXPECT_THROW(lk.inverseKinematics(7, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
               InvalidArgument);
  EXPECT_THROW(lk.jointLimits(4), InvalidArgument);
  expectThrowNaming<InvalidArgument>([&] { lk.linkPoseInBase("camera", q); }, {"camera"});
}

}  // namespace
}  // namespace walkvio::legs
