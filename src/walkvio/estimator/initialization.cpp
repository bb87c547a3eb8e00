#include "walkvio/estimator/initialization.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "walkvio/core/so3.hpp"

namespace walkvio::estimator {

Eigen::Quaterniond gravityAlignedRotation(const Eigen::Vector3d& mean_accel_body) {
  const Eigen::Quaterniond q =
      Eigen::Quaterniond::FromTwoVectors(mean_accel_body.normalized(), Eigen::Vector3d::UnitZ());
  // Remove the yaw so the world's heading starts at the body's.
  const double yaw = so3::yaw(q.toRotationMatrix());
  return (Eigen::Quaterniond(Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ())) * q).normalized();
}

std::optional<Se3> solvePnP(const std::vector<Eigen::Vector3d>& points_world,
                            const std::vector<Eigen::Vector2d>& xy_normalized,
                            const Se3& T_world_cam_guess, double focal_px) {
  if (points_world.size() < 6) return std::nullopt;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (std::size_t i = 0; i < points_world.size(); ++i) {
    object.emplace_back(points_world[i].x(), points_world[i].y(), points_world[i].z());
    image.emplace_back(xy_normalized[i].x(), xy_normalized[i].y());
  }
  const Se3 T_cam_world = T_world_cam_guess.inverse();
  cv::Mat R, rvec, tvec;
  cv::eigen2cv(Eigen::Matrix3d(T_cam_world.rotation()), R);
  cv::Rodrigues(R, rvec);
  cv::eigen2cv(Eigen::Vector3d(T_cam_world.translation()), tvec);
  const cv::Mat K = cv::Mat::eye(3, 3, CV_64F);
  std::vector<int> inliers;
  const bool ok = cv::solvePnPRansac(object, image, K, cv::Mat(), rvec, tvec, true, 100,
                                     3.0 / focal_px, 0.99, inliers, cv::SOLVEPNP_ITERATIVE);
  if (!ok || inliers.size() < 6) return std::nullopt;
  std::vector<cv::Point3d> object_in;
  std::vector<cv::Point2d> image_in;
  for (const int i : inliers) {
    object_in.push_back(object[static_cast<std::size_t>(i)]);
    image_in.push_back(image[static_cast<std::size_t>(i)]);
  }
  cv::solvePnP(object_in, image_in, K, cv::Mat(), rvec, tvec, true, cv::SOLVEPNP_ITERATIVE);
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d R_cam_world;
  Eigen::Vector3d t_cam_world;
  cv::cv2eigen(R, R_cam_world);
  cv::cv2eigen(tvec, t_cam_world);
  if (!R_cam_world.allFinite() || !t_cam_world.allFinite()) return std::nullopt;
  return Se3(R_cam_world, t_cam_world).inverse();
}

Eigen::Vector3d solveGyroBiasCorrection(const WindowState& window, int newest) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int i = 1; i <= newest; ++i) {
    const imu::Preintegration& pre = *window.preintegration[static_cast<std::size_t>(i)];
    const Eigen::Quaterniond q_prev = window.nav(i - 1).q_world_body;
    const Eigen::Quaterniond q_cur = window.nav(i).q_world_body;
    const Eigen::Matrix3d J = pre.jacobian().block<3, 3>(imu::kR, imu::kBg);
    const Eigen::Vector3d r =
        so3::log(Eigen::Quaterniond(pre.deltaQ().conjugate() * q_prev.conjugate() * q_cur));
    A += J.transpose() * J;
    b += J.transpose() * r;
  }
  return A.ldlt().solve(b);
}

}  // namespace walkvio::estimator
