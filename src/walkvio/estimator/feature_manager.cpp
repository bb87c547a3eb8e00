#include "walkvio/estimator/feature_manager.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <optional>

namespace walkvio::estimator {

bool FeatureManager::addFrame(int frame, const vision::FrameFeatures& features, double td_s,
                              double focal_px, double min_parallax_px, int min_tracked,
                              int min_long_tracks) {
  int tracked = 0, long_tracks = 0, new_features = 0;
  for (const vision::FeatureObservation& f : features.features) {
    FeatureFrameObservation obs;
    obs.x_left = Eigen::Vector3d(f.xy_left.x(), f.xy_left.y(), 1.0);
    obs.velocity_left = f.velocity_left;
    obs.stereo = f.has_right;
    if (f.has_right) {
      obs.x_right = Eigen::Vector3d(f.xy_right.x(), f.xy_right.y(), 1.0);
      obs.velocity_right = f.velocity_right;
    }
    obs.td_s = td_s;
    auto it = features_.find(f.id);
    if (it == features_.end() || it->second.endFrame() != frame - 1) {
      // A new feature (or one whose track broke): start it at this frame.
      FeatureTrack track;
      track.id = f.id;
      track.anchor_frame = frame;
      track.observations.push_back(obs);
      features_[f.id] = std::move(track);
      ++new_features;
    } else {
      it->second.observations.push_back(obs);
      ++tracked;
      if (it->second.observations.size() >= 4) ++long_tracks;
    }
  }
  last_tracked_ = tracked;
  if (frame < 2 || tracked < min_tracked || long_tracks < min_long_tracks ||
      new_features > tracked / 2) {
    return true;
  }
  // Mean parallax between frames frame-2 and frame-1 of features seen in both (and in `frame`).
  double parallax_sum = 0.0;
  int parallax_count = 0;
  for (const auto& [id, track] : features_) {
    if (track.anchor_frame <= frame - 2 && track.endFrame() >= frame - 1) {
      const auto& a = track.observations[static_cast<std::size_t>(frame - 2 - track.anchor_frame)];
      const auto& b = track.observations[static_cast<std::size_t>(frame - 1 - track.anchor_frame)];
      parallax_sum += (a.x_left.head<2>() - b.x_left.head<2>()).norm();
      ++parallax_count;
    }
  }
  if (parallax_count == 0) return true;
  return parallax_sum / parallax_count * focal_px >= min_parallax_px;
}

std::optional<Eigen::Vector3d> triangulateViews(const std::vector<Se3>& T_world_cam,
                                                const std::vector<Eigen::Vector3d>& x) {
  // Rows x * P3 - P1, y * P3 - P2 of each camera's projection P = [R^T | -R^T t] (world -> cam);
  // the point is the right singular vector of the smallest singular value.
  const std::size_t n = std::min(T_world_cam.size(), x.size());
  if (n < 2) return std::nullopt;
  Eigen::MatrixXd A(2 * static_cast<Eigen::Index>(n), 4);
  for (std::size_t k = 0; k < n; ++k) {
    const Se3 T_cam_world = T_world_cam[k].inverse();
    Eigen::Matrix<double, 3, 4> P;
    P.leftCols<3>() = T_cam_world.rotation();
    P.rightCols<1>() = T_cam_world.translation();
    const Eigen::Vector3d xn = x[k] / x[k].z();
    const auto row = static_cast<Eigen::Index>(2 * k);
    A.row(row) = xn.x() * P.row(2) - P.row(0);
    A.row(row + 1) = xn.y() * P.row(2) - P.row(1);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d X = svd.matrixV().col(3);
  if (!(std::abs(X(3)) > 1e-12)) return std::nullopt;
  return Eigen::Vector3d(X.head<3>() / X(3));
}

void FeatureManager::triangulate(const CameraPoses& poses, double max_depth_m) {
  std::vector<Se3> views;
  std::vector<Eigen::Vector3d> x;
  for (auto& [id, track] : features_) {
    if (track.depth_m > 0.0) continue;
    // Every observation in the window, left and right (multi-view DLT).
    views.clear();
    x.clear();
    for (std::size_t k = 0; k < track.observations.size(); ++k) {
      const FeatureFrameObservation& obs = track.observations[k];
      const std::size_t f = static_cast<std::size_t>(track.anchor_frame) + k;
      views.push_back(poses.T_world_cam0[f]);
      x.push_back(obs.x_left);
      if (obs.stereo) {
        views.push_back(poses.T_world_cam1[f]);
        x.push_back(obs.x_right);
      }
    }
    const auto p_world = triangulateViews(views, x);
    if (!p_world) continue;
    const std::size_t a = static_cast<std::size_t>(track.anchor_frame);
    const double depth = (poses.T_world_cam0[a].inverse() * *p_world).z();
    if (std::isfinite(depth) && depth > 0.1 && depth < max_depth_m) track.depth_m = depth;
  }
}

void FeatureManager::removeOldest(const Se3& T_world_cam_old, const Se3& T_world_cam_new) {
  for (auto it = features_.begin(); it != features_.end();) {
    FeatureTrack& track = it->second;
    if (track.anchor_frame != 0) {
      --track.anchor_frame;
      ++it;
      continue;
    }
    const Eigen::Vector3d x_old = track.observations.front().x_left;
    track.observations.erase(track.observations.begin());
    if (track.observations.size() < 2) {
      it = features_.erase(it);
      continue;
    }
    if (track.depth_m > 0.0) {
      const Eigen::Vector3d p_world = T_world_cam_old * (x_old * track.depth_m);
      const double depth = (T_world_cam_new.inverse() * p_world).z();
      track.depth_m = depth > 0.0 ? depth : -1.0;
    }
    ++it;
  }
}

void FeatureManager::removeOldestUninitialized() {
  for (auto it = features_.begin(); it != features_.end();) {
    FeatureTrack& track = it->second;
    if (track.anchor_frame != 0) {
      --track.anchor_frame;
      ++it;
      continue;
    }
    track.observations.erase(track.observations.begin());
    track.depth_m = -1.0;
    if (track.observations.empty()) {
      it = features_.erase(it);
    } else {
      ++it;
    }
  }
}

void FeatureManager::removeSecondNewest(int frame) {
  for (auto it = features_.begin(); it != features_.end();) {
    FeatureTrack& track = it->second;
    if (track.anchor_frame == frame + 1) {
      // Seen first in the newest frame: it becomes the second newest.
      track.anchor_frame = frame;
      ++it;
      continue;
    }
    if (track.endFrame() < frame) {
      ++it;
      continue;
    }
    const std::size_t k = static_cast<std::size_t>(frame - track.anchor_frame);
    track.observations.erase(track.observations.begin() + static_cast<std::ptrdiff_t>(k));
    // The anchor observation went: the depth referred to that camera, so triangulate again.
    if (k == 0) track.depth_m = -1.0;
    if (track.observations.empty()) {
      it = features_.erase(it);
    } else {
      ++it;
    }
  }
}

void FeatureManager::removeFailures() {
  for (auto it = features_.begin(); it != features_.end();) {
    it = it->second.failed ? features_.erase(it) : std::next(it);
  }
}

}  // namespace walkvio::estimator
