#pragma once
// Image renderer for the simulated courtyard. Each planar quad is rasterised through its
// image-to-texture homography (perspective-correct texture coordinates, near-plane clipping,
// z-buffer on 1/z), with mipmapped nearest-texel lookups, on a supersampled grid that is box
// filtered down to the output image (anti-aliasing). Flat shading per quad:
//   grey = albedo * (ambient + (1 - ambient) * max(0, n . sun)),
// and a smooth sky above everything: grey = horizon + (zenith - horizon) * max(0, sin(elevation)).
// All methods are const and keep no mutable state, so images may be rendered on several threads.

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "walkvio/core/se3.hpp"
#include "walkvio/sim/pinhole.hpp"
#include "walkvio/sim/world.hpp"

namespace walkvio::sim {

struct RenderConfig {
  int supersample = 2;             ///< samples per pixel along each axis (anti-aliasing), 1..4
  double ambient = 0.55;           ///< share of light that does not depend on the face normal
  Eigen::Vector3d sun_direction_world{0.45, 0.3, 0.84};  ///< towards the sun, normalised on use
  double sky_horizon_grey = 200.0;  ///< sky grey at the horizon
  double sky_zenith_grey = 228.0;   ///< sky grey straight up
  double near_m = 0.05;            ///< near clipping distance along the optical axis
  double lod_bias = 0.0;           ///< added to the mip level (log2 texels per sample)
  double lod_anisotropy = 0.5;     ///< mip level from the footprint area (0) .. its long axis (1)
};

class Renderer {
 public:
  /// Keeps a reference to world, which must outlive the renderer.
  /// Throws walkvio::InvalidArgument for an invalid config.
  Renderer(const World& world, const RenderConfig& config);
  Renderer(World&& world, const RenderConfig& config) = delete;

  /// mono8 image seen from the camera pose(s) T_world_cam. Several poses over the exposure are
  /// averaged (motion blur); one pose gives a sharp image. Deterministic and noise free.
  /// Throws walkvio::InvalidArgument for an empty pose list or a camera without pixels.
  cv::Mat render(const std::vector<Se3>& T_world_cam_over_exposure, const PinholeCamera& camera) const;

  /// Depth z [m] along the optical axis of the surface seen at each pixel centre (CV_32FC1),
  /// 0 where the pixel sees the sky. Same rasteriser as render(), one sample per pixel.
  cv::Mat renderDepth(const Se3& T_world_cam, const PinholeCamera& camera) const;

  /// First surface hit by the ray through pixel (u right, v down, pixel centres at integers), in
  /// world coordinates; nullopt for sky.
  std::optional<Eigen::Vector3d> castRay(const Se3& T_world_cam, const PinholeCamera& camera,
                                         const Eigen::Vector2d& pixel) const;

  const RenderConfig& config() const { return config_; }

 private:
  const World* world_;
  RenderConfig config_;
  std::vector<int> shade_q8_;  // per quad: light factor in 1/256
};

}  // namespace walkvio::sim
