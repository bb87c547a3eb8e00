// The robot config loader (src/walkvio/odometry/robot_config_yaml.cpp); the shipped configs'
// kinematics are checked in tests/odometry/test_shipped_robot_configs.cpp.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "legs/robot_configs.hpp"
#include "support/fixtures.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/odometry/robot_config_yaml.hpp"

namespace walkvio::odometry {
namespace {

// A valid config for the project's ANYmal C model; tests break one key at a time.
std::string validYaml(const std::string& urdf) {
  return "urdf: " + urdf + "\n" +
         "base_link: base\n"
         "legs:\n"
         "  LF: {joints: [LF_HAA, LF_HFE, LF_KFE], foot_link: LF_FOOT}\n"
         "  RF: {joints: [RF_HAA, RF_HFE, RF_KFE], foot_link: RF_FOOT}\n"
         "  LH: {joints: [LH_HAA, LH_HFE, LH_KFE], foot_link: LH_FOOT}\n"
         "  RH: {joints: [RH_HAA, RH_HFE, RH_KFE], foot_link: RH_FOOT}\n"
         "joint_order: [LF_HAA, LF_HFE, LF_KFE, RF_HAA, RF_HFE, RF_KFE,\n"
         "              LH_HAA, LH_HFE, LH_KFE, RH_HAA, RH_HFE, RH_KFE]\n"
         "T_body_base:\n"
         "  translation: [0.1, 0.2, 0.3]\n"
         "  quaternion_wxyz: [0.7071067811865476, 0, 0, -0.7071067811865476]\n"
         "foot_point_in_foot_link: [0, 0, 0.0225]\n"
         "foot_radius_m: 0.03\n"
         "encoder_noise_rad: 0.001\n";
}

std::string writeYaml(const std::string& test, const std::string& text) {
  const auto path = walkvio::testing::makeTempDir(test) / "robot.yaml";
  std::ofstream(path) << text;
  return path.string();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

std::string absoluteModel() { return (walkvio::testing::modelsDir() / "anymal_c.urdf").string(); }

/// Expects loadRobotConfig(path) to throw ConfigError naming the file and `key`.
void expectConfigError(const std::string& path, const std::string& key) {
  try {
    loadRobotConfig(path);
    ADD_FAILURE() << "no exception for key " << key;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(RobotConfigYaml, ReadsEveryKey) {
  const std::string path = writeYaml("yaml_all", validYaml(absoluteModel()));
  const legs::RobotConfig c = loadRobotConfig(path);
  EXPECT_EQ(c.urdf_path, absoluteModel());
  EXPECT_EQ(c.base_link, "base");
  EXPECT_EQ(c.legs[2].name, "LH");
  EXPECT_EQ(c.legs[2].joints, (std::vector<std::string>{"LH_HAA", "LH_HFE", "LH_KFE"}));
  EXPECT_EQ(c.legs[3].foot_link, "RH_FOOT");
  ASSERT_EQ(c.joint_order.size(), 12u);
  EXPECT_EQ(c.joint_order[11], "RH_KFE");
  EXPECT_LT((c.T_body_base.translation() - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-15);
  EXPECT_LT((c.T_body_base * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(0.1, -0.8, 0.3)).norm(),
            1e-15);
  EXPECT_LT((c.foot_point_in_foot_link - Eigen::Vector3d(0, 0, 0.0225)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(c.foot_radius_m, 0.03);
  EXPECT_DOUBLE_EQ(c.encoder_noise_rad, 0.001);
}

TEST(RobotConfigYaml, OptionalKeysKeepTheirDefaults) {
  std::string text = validYaml(absoluteModel());
  for (const char* line : {"base_link: base\n", "foot_point_in_foot_link: [0, 0, 0.0225]\n",
                           "foot_radius_m: 0.03\n", "encoder_noise_rad: 0.001\n"}) {
    text = replaced(text, line, "");
  }
  const legs::RobotConfig c = loadRobotConfig(writeYaml("yaml_defaults", text));
  EXPECT_EQ(c.base_link, "base");
  EXPECT_EQ(c.foot_point_in_foot_link, Eigen::Vector3d::Zero());
  EXPECT_EQ(c.foot_radius_m, 0.0);
  EXPECT_EQ(c.encoder_noise_rad, 0.0);
}

TEST(RobotConfigYaml, RelativeUrdfResolvesAgainstTheYamlFolder) {
  const std::string path = writeYaml("yaml_relative", validYaml("models/robot.urdf"));
  const legs::RobotConfig c = loadRobotConfig(path);
  EXPECT_EQ(std::filesystem::path(c.urdf_path),
            std::filesystem::path(path).parent_path() / "models" / "robot.urdf");
}

TEST(RobotConfigYaml, ReadsA4x4Transform) {
  const std::string text = replaced(
      validYaml(absoluteModel()),
      "  translation: [0.1, 0.2, 0.3]\n"
      "  quaternion_wxyz: [0.7071067811865476, 0, 0, -0.7071067811865476]\n",
      "  rows: 4\n  cols: 4\n  data: [0, 1, 0, 0.1,  -1, 0, 0, 0.2,  0, 0, 1, 0.3,  0, 0, 0, 1]\n");
  const legs::RobotConfig c = loadRobotConfig(writeYaml("yaml_matrix", text));
  EXPECT_LT((c.T_body_base * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(0.1, -0.8, 0.3)).norm(),
            1e-15);
  const std::string skewed = replaced(text, "data: [0, 1, 0, 0.1", "data: [0, 1.1, 0, 0.1");
  expectConfigError(writeYaml("yaml_matrix_bad", skewed), "T_body_base.data");
}

TEST(RobotConfigYaml, UnknownKeysAreRefused) {
  const std::string base = validYaml(absoluteModel());
  expectConfigError(writeYaml("yaml_unknown_top", base + "foot_radius: 0.03\n"), "foot_radius");
  expectConfigError(writeYaml("yaml_unknown_leg", replaced(base, "foot_link: LH_FOOT}",
                                                           "foot_link: LH_FOOT, "
                                                           "toe: x}")),
                    "legs.LH.toe");
  expectConfigError(writeYaml("yaml_unknown_legname", replaced(base, "  RH:", "  RR:")), "legs.RR");
  expectConfigError(writeYaml("yaml_unknown_tf", replaced(base, "  translation:", "  position:")),
                    "T_body_base.position");
}

TEST(RobotConfigYaml, MissingKeysAreRefused) {
  const std::string base = validYaml(absoluteModel());
  expectConfigError(
      writeYaml("yaml_missing_urdf", replaced(base, "urdf: " + absoluteModel() + "\n", "")),
      "urdf");
  expectConfigError(
      writeYaml("yaml_missing_order",
                replaced(base,
                         "joint_order: [LF_HAA, LF_HFE, LF_KFE, RF_HAA, RF_HFE, RF_KFE,\n"
                         "              LH_HAA, LH_HFE, LH_KFE, RH_HAA, RH_HFE, RH_KFE]\n",
                         "")),
      "joint_order");
  expectConfigError(writeYaml("yaml_missing_foot", replaced(base, ", foot_link: RF_FOOT}", "}")),
                    "legs.RF.foot_link");
}

TEST(RobotConfigYaml, IllTypedKeysAreRefused) {
  const std::string base = validYaml(absoluteModel());
  expectConfigError(
      writeYaml("yaml_type_radius", replaced(base, "foot_radius_m: 0.03", "foot_radius_m: big")),
      "foot_radius_m");
  expectConfigError(writeYaml("yaml_type_noise",
                              replaced(base, "encoder_noise_rad: 0.001", "encoder_noise_rad: -1")),
                    "encoder_noise_rad");
  expectConfigError(writeYaml("yaml_type_point", replaced(base, "[0, 0, 0.0225]", "[0, 0]")),
                    "foot_point_in_foot_link");
  expectConfigError(
      writeYaml("yaml_type_joints", replaced(base, "[LF_HAA, LF_HFE, LF_KFE]", "LF_HAA")),
      "legs.LF.joints");
  expectConfigError(writeYaml("yaml_type_joint",
                              replaced(base, "[LF_HAA, LF_HFE, LF_KFE]", "[LF_HAA, [x], LF_KFE]")),
                    "legs.LF.joints[1]");
  expectConfigError(
      writeYaml("yaml_type_quat",
                replaced(base, "[0.7071067811865476, 0, 0, -0.7071067811865476]", "[1, 0, 0, 1]")),
      "T_body_base.quaternion_wxyz");
  expectConfigError(
      writeYaml(
          "yaml_type_legs",
          replaced(base, "  RH: {joints: [RH_HAA, RH_HFE, RH_KFE], foot_link: RH_FOOT}\n", "")),
      "legs.RH");
}

TEST(RobotConfigYaml, SyntaxErrorNamesFileAndLine) {
  const std::string path = writeYaml("yaml_syntax", "urdf: a.urdf\nlegs: {LF: [unclosed\n");
  try {
    loadRobotConfig(path);
    ADD_FAILURE() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_GE(e.line(), 2u);
  }
  EXPECT_THROW(loadRobotConfig("/nonexistent/walkvio/robot.yaml"), ParseError);
}

}  // namespace
}  // namespace walkvio::odometry
