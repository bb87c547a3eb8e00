#pragma once
// Rasterisation of textured quads into a band of sample rows (internal to the renderer).
//
// For a sample at (x, y) the camera ray is d = ((x - cx) / fx, (y - cy) / fy, 1). On the quad's
// plane n . p = c (camera frame) the hit is p = d / w with w = 1/z = (n . d) / c, affine in (x, y).
// The texture coordinate s = k (u . (p - p0)) + s0 satisfies s w = k (u . d) + (s0 - k u . p0) w,
// also affine, so s = (s w) / w per sample (perspective-correct). The footprint of one sample on
// the plane has area z^3 / (fx fy |c|) [m^2], which gives the mip level
//   level = 0.5 log2(k^2 / (fx fy |c|)) + 1.5 log2 z  (+ anisotropy and bias terms).
//
// A quad is prepared once per camera pose (clipping at the near plane, projection, coefficients),
// then drawn band by band so that the sample buffers of a band stay in cache.

#include <array>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "walkvio/sim/texture.hpp"
#include "walkvio/sim/world.hpp"

namespace walkvio::sim::detail {

/// Intrinsics of the sample grid (the camera's, scaled by the supersampling factor).
struct SampleGrid {
  int width = 0;
  int height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
};

/// Sample rows [row_begin, row_end) of the grid; buffers hold (y - row_begin) * width + x.
struct SampleBand {
  int row_begin = 0;
  int row_end = 0;
  int width = 0;
  std::uint8_t* grey = nullptr;
  float* inv_depth = nullptr;  ///< 1/z [1/m]; 0 = nothing drawn yet (sky)
};

struct RasterSettings {
  double near_m = 0.05;
  double lod_bias = 0.0;
  double lod_anisotropy = 0.5;
};

/// Affine function of the sample position: value = x * dx + y * dy + c.
struct Affine {
  double dx = 0.0, dy = 0.0, c = 0.0;
};

/// A quad clipped, projected and set up for one camera pose.
struct PreparedQuad {
  std::array<double, 8> px{};  ///< polygon vertices in sample coordinates
  std::array<double, 8> py{};
  int count = 0;
  int row_begin = 0;  ///< sample rows the polygon may cover: [row_begin, row_end)
  int row_end = 0;
  Affine w;  ///< 1/z
  Affine s;  ///< s / z
  Affine t;  ///< t / z
  const Texture* texture = nullptr;  ///< null: plain
  std::uint8_t plain_grey = 0;       ///< shaded grey of a plain quad
  int shade_q8 = 256;                ///< light factor in 1/256 for textured quads
  float lod_k = 0.0f;                ///< mip level = lod_k - lod_gamma * log2(1/z)
  float lod_gamma = 1.5f;
};

/// Sets up the visible side of quad for the camera T_cam_world = (R_cam_world, t_cam_world);
/// nullopt if it faces away, lies behind the near plane or outside the grid's rows.
std::optional<PreparedQuad> prepareQuad(const Quad& quad, const Texture* texture, int shade_q8,
                                        const Eigen::Matrix3d& R_cam_world, const Eigen::Vector3d& t_cam_world,
                                        const SampleGrid& grid, const RasterSettings& settings);

/// Draws the prepared quad into band where it is nearer than what band holds.
void drawQuad(const PreparedQuad& quad, SampleBand& band);

}  // namespace walkvio::sim::detail
