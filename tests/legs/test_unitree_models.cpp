// The shipped Unitree models (models/go1.urdf, models/go2.urdf) against the published unitree_ros
// descriptions in ../shared/robots: the same foot positions and IMU placement at a set of joint
// angles. The reference files are test data only; without them the tests skip.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "legs/robot_configs.hpp"
#include "support/fixtures.hpp"
#include "walkvio/legs/leg_kinematics.hpp"

namespace walkvio::legs {
namespace {

using testing::modelsDir;
using testing::sharedDir;
using testing::unitreeConfig;

// Required agreement of each foot position [m].
constexpr double kFootAgreement = 1e-3;

/// Joint vectors to compare at: zero, the standing pose (0, 0.9, -1.8) on every leg, and random
/// angles inside the published limits of both robots (hip +-0.8, thigh [-0.5, 3.4],
/// calf [-2.7, -0.9]).
std::vector<Eigen::VectorXd> jointSamples() {
  std::vector<Eigen::VectorXd> samples{Eigen::VectorXd::Zero(12)};
  Eigen::VectorXd stand(12);
  for (int leg = 0; leg < kNumLegs; ++leg) stand.segment<3>(3 * leg) << 0.0, 0.9, -1.8;
  samples.push_back(stand);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> hip(-0.8, 0.8);
  std::uniform_real_distribution<double> thigh(-0.5, 3.4);
  std::uniform_real_distribution<double> calf(-2.7, -0.9);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(12);
    for (int leg = 0; leg < kNumLegs; ++leg) q.segment<3>(3 * leg) << hip(rng), thigh(rng), calf(rng);
    samples.push_back(q);
  }
  return samples;
}

void expectMatchesReference(const std::string& robot, const std::string& imu_link) {
  const auto reference = sharedDir() / "robots" / (robot + ".urdf");
  if (!std::filesystem::exists(reference)) {
    GTEST_SKIP() << "reference description " << reference
                 << " is absent (../shared/robots missing): model " << robot
                 << ".urdf not compared";
  }
  const LegKinematics ours(unitreeConfig((modelsDir() / (robot + ".urdf")).string()));
  const LegKinematics ref(unitreeConfig(reference.string()));
  double max_diff = 0.0;
  for (const Eigen::VectorXd& q : jointSamples()) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double d = (ours.footPositionBody(leg, q) - ref.footPositionBody(leg, q)).norm();
      max_diff = std::max(max_diff, d);
      EXPECT_LT(d, kFootAgreement) << robot << " leg " << legNames()[static_cast<std::size_t>(leg)]
                                   << " q " << q.transpose();
    }
  }
  ::testing::Test::RecordProperty("max_foot_difference_m", std::to_string(max_diff));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(12);
  EXPECT_LT((ours.linkPoseInBase(imu_link, zero).matrix() -
             ref.linkPoseInBase(imu_link, zero).matrix())
                .norm(),
            1e-12)
      << robot << " " << imu_link;
}

TEST(UnitreeModels, Go1MatchesReference) { expectMatchesReference("go1", "imu_link"); }

TEST(UnitreeModels, Go2MatchesReference) { expectMatchesReference("go2", "imu"); }

// Published foot positions (5 decimals) of the models alone, so they are checked without
// ../shared: Go2 FL and Go1 FR at the standing pose (0, 0.9, -1.8).
TEST(UnitreeModels, PublishedStandingFootPositions) {
  constexpr double kPublished = 5e-6 + 1e-12;
  const Eigen::Vector3d stand(0.0, 0.9, -1.8);
  const LegKinematics go2(unitreeConfig((modelsDir() / "go2.urdf").string()));
  EXPECT_LT((go2.footPositionBody(0, testing::legJoints(12, go2.legJointIndices(0), stand)) -
             Eigen::Vector3d(0.1934, 0.142, -0.26481))
                .cwiseAbs()
                .maxCoeff(),
            kPublished);
  const LegKinematics go1(unitreeConfig((modelsDir() / "go1.urdf").string()));
  EXPECT_LT((go1.footPositionBody(1, testing::legJoints(12, go1.legJointIndices(1), stand)) -
             Eigen::Vector3d(0.1881, -0.12675, -0.26481))
                .cwiseAbs()
                .maxCoeff(),
            kPublished);
}

}  // namespace
}  // namespace walkvio::legs
