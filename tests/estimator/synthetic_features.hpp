#pragma once
// Synthetic stereo feature tracks for estimator tests: landmarks on the walls of a 20 m x 20 m
// room, projected into a forward-looking stereo pair (fx = fy = 385.75, 640 x 480, 5 cm baseline)
// along a closed-form trajectory, with Gaussian pixel noise; ids persist while a landmark stays in
// view.

#include <map>
#include <random>

#include "scenario.hpp"
#include "walkvio/vision/frame_features.hpp"

namespace walkvio::testing {

struct SyntheticStereo {
  Se3 T_body_cam0, T_body_cam1;
  double f = 385.75, cx = 319.5, cy = 239.5;
  int width = 640, height = 480;
  std::vector<Eigen::Vector3d> landmarks;

  explicit SyntheticStereo(std::uint64_t seed) {
    const Eigen::Matrix3d R_b_c = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
    const double half_b = 0.025;  // 5 cm baseline, as the D435i
    T_body_cam0 = Se3(R_b_c, Eigen::Vector3d(0.3, half_b, 0.1));
    T_body_cam1 = Se3(R_b_c, Eigen::Vector3d(0.3, -half_b, 0.1));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> along(-10.0, 10.0), height_m(0.0, 3.0);
    for (int i = 0; i < 3000; ++i) {
      const double s = along(rng), z = height_m(rng);
      switch (i % 4) {
        case 0:
          landmarks.emplace_back(10.0, s, z);
          break;
        case 1:
          landmarks.emplace_back(-10.0, s, z);
          break;
        case 2:
          landmarks.emplace_back(s, 10.0, z);
          break;
        default:
          landmarks.emplace_back(s, -10.0, z);
          break;
      }
    }
  }

  /// Pixel of a world point in a camera, if in view.
  std::optional<Eigen::Vector2d> project(const Se3& T_world_cam, const Eigen::Vector3d& p_w) const {
    const Eigen::Vector3d p = T_world_cam.inverse() * p_w;
    if (p.z() < 0.3) return std::nullopt;
    const Eigen::Vector2d uv(f * p.x() / p.z() + cx, f * p.y() / p.z() + cy);
    if (uv.x() < 5 || uv.y() < 5 || uv.x() > width - 6 || uv.y() > height - 6) return std::nullopt;
    return uv;
  }
};

/// Generates FrameFeatures over time, keeping ids while landmarks stay visible.
class SyntheticTracker {
 public:
  SyntheticTracker(const SyntheticStereo& rig, double pixel_sigma, std::uint64_t seed)
      : rig_(rig), noise_(0.0, pixel_sigma), rng_(seed) {}

  vision::FrameFeatures frame(const Scenario& s, TimeNs t_ns, int max_features = 150) {
    const double t = nsToSeconds(t_ns);
    const Se3 T_w_b(Eigen::Quaterniond(s.R(t)), s.p(t));
    const Se3 T_w_c0 = T_w_b * rig_.T_body_cam0, T_w_c1 = T_w_b * rig_.T_body_cam1;
    vision::FrameFeatures out;
    out.t_ns = t_ns;
    std::map<std::size_t, std::uint64_t> next_ids;
    // Keep the tracked ones first, then add new ones up to max_features.
    std::vector<std::size_t> candidates;
    for (const auto& [lm, id] : ids_) candidates.push_back(lm);
    for (std::size_t lm = 0; lm < rig_.landmarks.size(); ++lm) {
      if (!ids_.count(lm)) candidates.push_back(lm);
    }
    for (const std::size_t lm : candidates) {
      if (static_cast<int>(out.features.size()) >= max_features) break;
      const auto uv0 = rig_.project(T_w_c0, rig_.landmarks[lm]);
      if (!uv0) continue;
      vision::FeatureObservation obs;
      const auto known = ids_.find(lm);
      obs.id = known != ids_.end() ? known->second : next_id_++;
      obs.uv_left = *uv0 + Eigen::Vector2d(noise_(rng_), noise_(rng_));
      obs.xy_left = (obs.uv_left - Eigen::Vector2d(rig_.cx, rig_.cy)) / rig_.f;
      if (const auto uv1 = rig_.project(T_w_c1, rig_.landmarks[lm])) {
        obs.has_right = true;
        obs.uv_right = *uv1 + Eigen::Vector2d(noise_(rng_), noise_(rng_));
        obs.xy_right = (obs.uv_right - Eigen::Vector2d(rig_.cx, rig_.cy)) / rig_.f;
      }
      next_ids[lm] = obs.id;
      out.features.push_back(obs);
    }
    std::sort(out.features.begin(), out.features.end(),
              [](const auto& a, const auto& b) { return a.id < b.id; });
    ids_ = std::move(next_ids);
    return out;
  }

 private:
  const SyntheticStereo& rig_;
  std::normal_distribution<double> noise_;
  std::mt19937_64 rng_;
  std::map<std::size_t, std::uint64_t> ids_;
  std::uint64_t next_id_ = 0;
};

}  // namespace walkvio::testing
