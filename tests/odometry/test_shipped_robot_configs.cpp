// The shipped robot configs (config/robots/*.yaml) against their URDF kinematics: T_body_base is
// the inverse of the IMU link's pose in the base, feet and joint order match the models.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "legs/robot_configs.hpp"
#include "support/fixtures.hpp"
#include "walkvio/odometry/robot_config_yaml.hpp"
#include "walkvio/legs/leg_kinematics.hpp"

namespace walkvio::odometry {
namespace {

std::filesystem::path robotsDir() {
  return std::filesystem::path(WALKVIO_SOURCE_DIR) / "config" / "robots";
}

/// Loads a shipped config, builds the kinematics and checks T_body_base = T_base_imu^-1.
void expectShippedConfigConsistent(const std::string& yaml, const std::string& imu_link) {
  const legs::RobotConfig config = loadRobotConfig((robotsDir() / yaml).string());
  if (!std::filesystem::exists(config.urdf_path)) {
    GTEST_SKIP() << "URDF " << config.urdf_path << " of " << yaml
                 << " is absent (../shared/robots missing)";
  }
  const legs::LegKinematics lk(config);
  EXPECT_EQ(lk.numJoints(), 12);
  const Se3 T_base_imu = lk.linkPoseInBase(imu_link, Eigen::VectorXd::Zero(12));
  // The YAML writes the transform to 16 digits; 1e-9 covers the reference files' truncated pi/2.
  EXPECT_LT((config.T_body_base.matrix() - T_base_imu.inverse().matrix()).norm(), 1e-9) << yaml;
  EXPECT_GT(config.foot_radius_m, 0.0);
  EXPECT_GT(config.encoder_noise_rad, 0.0);
}

TEST(ShippedRobotConfigs, AnymalC) {
  expectShippedConfigConsistent("anymal_c.yaml", "imu_link");
  const legs::RobotConfig c = loadRobotConfig((robotsDir() / "anymal_c.yaml").string());
  EXPECT_TRUE(std::filesystem::exists(c.urdf_path)) << c.urdf_path;
  const legs::LegKinematics lk(c);
  // Foot sphere centre 0.0225 m above LF_FOOT at q = 0, seen from the IMU.
  const Eigen::Vector3d expected = c.T_body_base * Eigen::Vector3d(0.44775, 0.30116, -0.60047);
  EXPECT_LT((lk.footPositionBody(0, Eigen::VectorXd::Zero(12)) - expected).norm(), 5e-6);
}
TEST(ShippedRobotConfigs, AnymalB) { expectShippedConfigConsistent("anymal_b.yaml", "imu_link"); }
TEST(ShippedRobotConfigs, Go1) { expectShippedConfigConsistent("go1.yaml", "imu_link"); }
TEST(ShippedRobotConfigs, Go2) {
  expectShippedConfigConsistent("go2.yaml", "imu");
  const auto sensor =
      walkvio::testing::fixturesDir() / "go2_mujoco_sim" / "mav0" / "leg0" / "sensor.yaml";
  WALKVIO_REQUIRE_FIXTURE(sensor);
  // The joint order matches the fixture's joint_states columns.
  const legs::RobotConfig c = loadRobotConfig((robotsDir() / "go2.yaml").string());
  std::ifstream in(sensor);
  std::string line;
  std::string names;
  while (std::getline(in, line)) {
    if (line.rfind("joint_names:", 0) == 0) names = line;
  }
  std::string expected = "joint_names: [";
  for (std::size_t i = 0; i < c.joint_order.size(); ++i) {
    expected += (i == 0 ? "" : ", ") + c.joint_order[i];
  }
  EXPECT_EQ(names, expected + "]");
}

}  // namespace
}  // namespace walkvio::odometry
