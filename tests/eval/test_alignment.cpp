#include <gtest/gtest.h>

#include <random>

#include "walkvio/core/so3.hpp"
#include "walkvio/eval/alignment.hpp"

namespace walkvio::eval {
namespace {

struct Cloud {
  Eigen::Matrix3Xd est;
  Eigen::Matrix3Xd gt;
};

Cloud makeCloud(double scale, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, int n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-5.0, 5.0);  // test data only: no cross-library need
  Cloud c{Eigen::Matrix3Xd(3, n), Eigen::Matrix3Xd(3, n)};
  for (int i = 0; i < n; ++i) {
    c.est.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.gt.col(i) = scale * R * c.est.col(i) + t;
  }
  return c;
}

TEST(Umeyama, RecoversAKnownSim3) {
  const Eigen::Matrix3d R = so3::exp(Eigen::Vector3d(0.3, -1.1, 2.0));
  const Eigen::Vector3d t(1.0, -2.0, 0.5);
  const Cloud c = makeCloud(1.7, R, t, 50);
  const AlignmentResult r = umeyama(c.gt, c.est, false, false);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(r.alignment.scale, 1.7, 1e-12);
  EXPECT_LT((r.alignment.R_gt_est - R).norm(), 1e-12);
  EXPECT_LT((r.alignment.t_gt_est - t).norm(), 1e-12);
}

TEST(Umeyama, RecoversAKnownSe3AndYaw) {
  const Eigen::Vector3d t(-3.0, 4.0, 1.0);
  const Eigen::Matrix3d R = so3::exp(Eigen::Vector3d(-0.2, 0.4, 0.9));
  const AlignmentResult se3 =
      umeyama(makeCloud(1.0, R, t, 30).gt, makeCloud(1.0, R, t, 30).est, true, false);
  ASSERT_TRUE(se3.ok);
  EXPECT_LT((se3.alignment.R_gt_est - R).norm(), 1e-12);
  EXPECT_LT((se3.alignment.t_gt_est - t).norm(), 1e-12);
  EXPECT_EQ(se3.alignment.scale, 1.0);

  const Eigen::Matrix3d Rz = so3::rotZ(-2.5);
  const Cloud c = makeCloud(1.0, Rz, t, 30);
  const AlignmentResult yaw = umeyama(c.gt, c.est, true, true);
  ASSERT_TRUE(yaw.ok);
  EXPECT_LT((yaw.alignment.R_gt_est - Rz).norm(), 1e-12);
  EXPECT_LT((yaw.alignment.t_gt_est - t).norm(), 1e-12);
}

TEST(Umeyama, ReportsDegenerateInput) {
  Eigen::Matrix3Xd same(3, 5);
  same.setOnes();
  EXPECT_FALSE(umeyama(same, same, false, false).ok);  // coincident points
  EXPECT_FALSE(umeyama(same, same, true, true).ok);    // no horizontal extent
  Eigen::Matrix3Xd line(3, 5);
  for (int i = 0; i < 5; ++i) line.col(i) = Eigen::Vector3d(i, 2.0 * i, 0.5 * i);
  const AlignmentResult r = umeyama(line, line, true, false);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("collinear"), std::string::npos);
  EXPECT_FALSE(umeyama(Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0), true, false).ok);
  Eigen::Matrix3Xd nan_points = line;
  nan_points(0, 0) = std::nan("");
  EXPECT_FALSE(umeyama(nan_points, line, true, true).ok);
}

TEST(AlignTrajectory, FirstFramesAndSinglePose) {
  const Eigen::Matrix3d Rz = so3::rotZ(0.8);
  const Eigen::Vector3d t(1.0, 2.0, 3.0);
  std::vector<Eigen::Vector3d> p_est, p_gt;
  std::vector<Eigen::Matrix3d> R_est, R_gt;
  for (int i = 0; i < 20; ++i) {
    p_est.emplace_back(std::cos(0.3 * i), std::sin(0.2 * i), 0.1 * i);
    R_est.push_back(so3::exp(Eigen::Vector3d(0.01 * i, 0.0, 0.1 * i)));
    p_gt.push_back(Rz * p_est.back() + t);
    R_gt.push_back(Rz * R_est.back());
  }
  // Corrupt the later ground truth: aligning on the first 10 frames must ignore it.
  for (int i = 10; i < 20; ++i) p_gt[static_cast<std::size_t>(i)].x() += 5.0;
  const AlignmentResult first10 =
      alignTrajectory(p_est, R_est, p_gt, R_gt, AlignmentType::kPosYaw, 10);
  ASSERT_TRUE(first10.ok);
  EXPECT_LT((first10.alignment.R_gt_est - Rz).norm(), 1e-12);
  EXPECT_LT((first10.alignment.t_gt_est - t).norm(), 1e-12);

  const AlignmentResult single = alignTrajectory(p_est, R_est, p_gt, R_gt, AlignmentType::kSe3, 1);
  ASSERT_TRUE(single.ok);
  EXPECT_LT((single.alignment.R_gt_est - Rz).norm(), 1e-12);
  EXPECT_LT((single.alignment.t_gt_est - t).norm(), 1e-12);

  EXPECT_TRUE(alignTrajectory(p_est, R_est, p_gt, R_gt, AlignmentType::kNone).ok);
  EXPECT_FALSE(alignTrajectory(p_est, R_est, p_gt, R_gt, AlignmentType::kSim3, 1).ok);
  EXPECT_FALSE(alignTrajectory({}, {}, {}, {}, AlignmentType::kPosYaw).ok);
}

TEST(AlignmentType, ParsesNames) {
  for (const auto type :
       {AlignmentType::kPosYaw, AlignmentType::kSe3, AlignmentType::kSim3, AlignmentType::kNone}) {
    EXPECT_EQ(parseAlignmentType(toString(type)), type);
  }
  EXPECT_FALSE(parseAlignmentType("yaw"));
}

}  // namespace
}  // namespace walkvio::eval
