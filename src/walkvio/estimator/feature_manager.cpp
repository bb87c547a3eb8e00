#include "walkvio/estimator/feature_manager.hpp"

#include <Eigen/SVD>
#include <cmath>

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

Eigen::Vector3d triangulateTwoView(const Se3& T_world_cam0, const Eigen::Vector3d& x0,
                                   const Se3& T_world_cam1, const Eigen::Vector3d& x1) {
  // Rows x * P3 - P1, y * P3 - P2 of each camera's projection P = [R^T | -R^T t] (world -> cam).
  Eigen::Matrix4d A;
  const auto addRows = [&A](int row, const Se3& T_world_cam, const Eigen::Vector3d& x) {
    const Se3 T_cam_world = T_world_cam.inverse();
    Eigen::Matrix<double, 3, 4> P;
    P.leftCols<3>() = T_cam_world.rotation();
    P.rightCols<1>() = T_cam_world.translation();
    A.row(row) = x.x() * P.row(2) - P.row(0);
    A.row(row + 1) = x.y() * P.row(2) - P.row(1);
  };
  addRows(0, T_world_cam0, x0 / x0.z());
  addRows(2, T_world_cam1, x1 / x1.z());
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d X = svd.matrixV().col(3);
  return X.head<3>() / X(3);
}

void FeatureManager::triangulate(const CameraPoses& poses, double max_depth_m) {
  for (auto& [id, track] : features_) {
    if (track.depth_m > 0.0) continue;
    const std::size_t a = static_cast<std::size_t>(track.anchor_frame);
    const FeatureFrameObservation& first = track.observations.front();
    Eigen::Vector3d p_world;
    if (first.stereo) {
      p_world = triangulateTwoView(poses.T_world_cam0[a], first.x_left, poses.T_world_cam1[a],
                                   first.x_right);
    } else if (track.observations.size() >= 2) {
      p_world = triangulateTwoView(poses.T_world_cam0[a], first.x_left, poses.T_world_cam0[a + 1],
                                   track.observations[1].x_left);
    } else {
      continue;
    }
    const double depth = (poses.T_world_cam0[a].inverse() * p_world).z();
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
