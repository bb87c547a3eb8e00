#include "walkvio/sim/render_raster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace walkvio::sim::detail {
namespace {

/// log2(v) for v > 0, exact at powers of two and linear in between (error < 0.09): enough to
/// pick a mip level, and only integer and exact float operations, so it is reproducible.
inline float fastLog2(float v) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof(bits));
  const auto exponent = static_cast<float>(static_cast<int>((bits >> 23) & 0xFFu) - 127);
  bits = (bits & 0x7FFFFFu) | 0x3F800000u;
  float mantissa = 0.0f;
  std::memcpy(&mantissa, &bits, sizeof(mantissa));
  return exponent + (mantissa - 1.0f);
}

/// Largest integer <= v for |v| < 2^31.
inline int floorToInt(float v) {
  const int i = static_cast<int>(v);
  return i - static_cast<int>(v < static_cast<float>(i));
}

/// Sutherland-Hodgman clip of the quad's camera-frame corners against z >= near; returns the
/// vertex count (0 or 3..5).
int clipNear(const std::array<Eigen::Vector3d, 4>& in, double near_m, std::array<Eigen::Vector3d, 8>& out) {
  int count = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3d& a = in[i];
    const Eigen::Vector3d& b = in[(i + 1) % in.size()];
    const bool a_in = a.z() >= near_m;
    const bool b_in = b.z() >= near_m;
    if (a_in) out[static_cast<std::size_t>(count++)] = a;
    if (a_in != b_in) {
      const double f = (near_m - a.z()) / (b.z() - a.z());
      Eigen::Vector3d p = a + f * (b - a);
      p.z() = near_m;
      out[static_cast<std::size_t>(count++)] = p;
    }
  }
  return count < 3 ? 0 : count;
}

/// Calls span(y, x_begin, x_end) for every sample row of the band the convex polygon covers
/// (sample centres at integers, half-open on the right and bottom so that neighbouring quads
/// share no samples).
template <typename SpanFn>
void forEachSpan(const PreparedQuad& quad, const SampleBand& band, SpanFn&& span) {
  const int row_begin = std::max(quad.row_begin, band.row_begin);
  const int row_end = std::min(quad.row_end, band.row_end);
  const auto& px = quad.px;
  const auto& py = quad.py;
  for (int y = row_begin; y < row_end; ++y) {
    const double yd = y;
    double x_left = std::numeric_limits<double>::infinity();
    double x_right = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < quad.count; ++i) {
      const auto a = static_cast<std::size_t>(i);
      const auto b = static_cast<std::size_t>((i + 1) % quad.count);
      const bool crosses = (py[a] <= yd && yd < py[b]) || (py[b] <= yd && yd < py[a]);
      if (!crosses) continue;
      const double x = px[a] + (yd - py[a]) * (px[b] - px[a]) / (py[b] - py[a]);
      x_left = std::min(x_left, x);
      x_right = std::max(x_right, x);
    }
    if (!(x_left < x_right)) continue;
    const int x_begin = static_cast<int>(std::max(0.0, std::ceil(x_left)));
    const int x_end = static_cast<int>(std::min(static_cast<double>(band.width), std::ceil(x_right)));
    if (x_begin < x_end) span(y, x_begin, x_end);
  }
}

/// Projects the clipped polygon (out.count vertices) into sample coordinates and sets the rows
/// it may cover; false if it lies outside the grid or covers no sample row.
bool projectPolygon(const std::array<Eigen::Vector3d, 8>& clipped, const SampleGrid& grid, PreparedQuad& out) {
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  for (int i = 0; i < out.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Vector3d& p = clipped[k];
    out.px[k] = grid.fx * p.x() / p.z() + grid.cx;
    out.py[k] = grid.fy * p.y() / p.z() + grid.cy;
    x_min = std::min(x_min, out.px[k]);
    x_max = std::max(x_max, out.px[k]);
    y_min = std::min(y_min, out.py[k]);
    y_max = std::max(y_max, out.py[k]);
  }
  if (x_max < 0.0 || x_min > grid.width || y_max < 0.0 || y_min > grid.height) return false;
  out.row_begin = static_cast<int>(std::max(0.0, std::ceil(y_min)));
  out.row_end = static_cast<int>(std::min(static_cast<double>(grid.height), std::ceil(y_max)));
  return out.row_begin < out.row_end;
}

/// scale (a . d) as an affine function of the sample position, d = ((x - cx) / fx, (y - cy) / fy, 1);
/// with a = n and scale = 1/c it is 1/z = (n . d) / c.
Affine rayAffine(const Eigen::Vector3d& a, double scale, const SampleGrid& grid) {
  return Affine{scale * a.x() / grid.fx, scale * a.y() / grid.fy,
                scale * (a.z() - a.x() * grid.cx / grid.fx - a.y() * grid.cy / grid.fy)};
}

/// Sets out.s, out.t (needs out.w) and the mip level coefficients out.lod_k, out.lod_gamma.
void setTextureCoefficients(const Quad& quad, const Texture& texture, double c, const Eigen::Vector3d& p0_cam,
                            const Eigen::Vector3d& u_cam, const Eigen::Vector3d& v_cam, const SampleGrid& grid,
                            const RasterSettings& settings, PreparedQuad& out) {
  // s w = k (u . d) + ks w, with ks = s0 - k u . p0 reduced modulo the texture size (the
  // texture wraps with that period at every level), which keeps the float values small.
  const double k = quad.texels_per_m;
  const double size = static_cast<double>(texture.size());
  const Eigen::Vector3d u_unit = u_cam.normalized();
  const Eigen::Vector3d v_unit = v_cam.normalized();
  const double ks = std::fmod(quad.texel_offset.x() - k * u_unit.dot(p0_cam), size);
  const double kt = std::fmod(quad.texel_offset.y() - k * v_unit.dot(p0_cam), size);
  const Affine su = rayAffine(u_unit, k, grid);
  const Affine tv = rayAffine(v_unit, k, grid);
  out.s = Affine{su.dx + ks * out.w.dx, su.dy + ks * out.w.dy, su.c + ks * out.w.c};
  out.t = Affine{tv.dx + kt * out.w.dx, tv.dy + kt * out.w.dy, tv.c + kt * out.w.c};
  const double abs_c = -c;
  const double beta = settings.lod_anisotropy;
  out.lod_k = static_cast<float>(0.5 * std::log2(k * k / (grid.fx * grid.fy * abs_c)) - 0.5 * beta * std::log2(abs_c) +
                                 settings.lod_bias);
  out.lod_gamma = static_cast<float>(1.5 + 0.5 * beta);
}

/// Draws a plain (untextured) quad: its shaded grey wherever it is nearer.
void drawPlainQuad(const PreparedQuad& quad, SampleBand& band) {
  const int width = band.width;
  const auto wx = static_cast<float>(quad.w.dx);
  const auto rowOffset = [&](int y) { return static_cast<std::ptrdiff_t>(y - band.row_begin) * width; };
  const std::uint8_t grey = quad.plain_grey;
  forEachSpan(quad, band, [&](int y, int x_begin, int x_end) {
    const auto row_w = static_cast<float>(quad.w.dy * y + quad.w.c);
    float* z_row = band.inv_depth + rowOffset(y);
    std::uint8_t* g_row = band.grey + rowOffset(y);
    for (int x = x_begin; x < x_end; ++x) {
      const float wz = row_w + wx * static_cast<float>(x);
      if (wz > z_row[x]) {
        z_row[x] = wz;
        g_row[x] = grey;
      }
    }
  });
}

/// Fills the per-level texel pointers, log2 sizes and 2^-level scales; returns the last level used.
int mipTables(const Texture& texture, std::array<const std::uint8_t*, 16>& level, std::array<int, 16>& log2_size,
              std::array<float, 16>& scale) {
  const int max_level = std::min(texture.levels(), static_cast<int>(level.size())) - 1;
  for (int l = 0; l <= max_level; ++l) {
    const auto i = static_cast<std::size_t>(l);
    level[i] = texture.level(l);
    log2_size[i] = texture.sizeLog2() - l;
    scale[i] = std::ldexp(1.0f, -l);
  }
  return max_level;
}

}  // namespace

std::optional<PreparedQuad> prepareQuad(const Quad& quad, const Texture* texture, int shade_q8,
                                        const Eigen::Matrix3d& R_cam_world, const Eigen::Vector3d& t_cam_world,
                                        const SampleGrid& grid, const RasterSettings& settings) {
  const Eigen::Vector3d p0_cam = R_cam_world * quad.corner_world + t_cam_world;
  const Eigen::Vector3d n_cam = R_cam_world * quad.normal();
  // Plane n . p = c in the camera frame; the visible side faces the camera centre, so c < 0.
  const double c = n_cam.dot(p0_cam);
  if (!(c < -1e-9)) return std::nullopt;

  const Eigen::Vector3d u_cam = R_cam_world * quad.edge_u_world;
  const Eigen::Vector3d v_cam = R_cam_world * quad.edge_v_world;
  const std::array<Eigen::Vector3d, 4> corners = {p0_cam, p0_cam + u_cam, p0_cam + u_cam + v_cam, p0_cam + v_cam};
  std::array<Eigen::Vector3d, 8> clipped;
  PreparedQuad out;
  out.count = clipNear(corners, settings.near_m, clipped);
  if (out.count == 0) return std::nullopt;
  if (!projectPolygon(clipped, grid, out)) return std::nullopt;
  out.w = rayAffine(n_cam, 1.0 / c, grid);
  out.shade_q8 = shade_q8;
  out.plain_grey = static_cast<std::uint8_t>((quad.albedo * shade_q8 + 128) >> 8);
  if (texture == nullptr) return out;

  setTextureCoefficients(quad, *texture, c, p0_cam, u_cam, v_cam, grid, settings, out);
  out.texture = texture;
  return out;
}

void drawQuad(const PreparedQuad& quad, SampleBand& band) {
  if (quad.texture == nullptr) {
    drawPlainQuad(quad, band);
    return;
  }
  const int width = band.width;
  const auto wx = static_cast<float>(quad.w.dx);
  const auto rowOffset = [&](int y) { return static_cast<std::ptrdiff_t>(y - band.row_begin) * width; };
  std::array<const std::uint8_t*, 16> level{};
  std::array<int, 16> log2_size{};
  std::array<float, 16> scale{};  // 2^-level
  const int max_level = mipTables(*quad.texture, level, log2_size, scale);
  const float lod_k = quad.lod_k;
  const float lod_gamma = quad.lod_gamma;
  const int shade_q8 = quad.shade_q8;
  const auto sx = static_cast<float>(quad.s.dx);
  const auto tx = static_cast<float>(quad.t.dx);
  const auto levelAt = [&](float wz) {
    const float lod = lod_k - lod_gamma * fastLog2(wz);
    return static_cast<std::size_t>(lod > 0.0f ? std::min(static_cast<int>(lod), max_level) : 0);
  };
  forEachSpan(quad, band, [&](int y, int x_begin, int x_end) {
    const auto row_w = static_cast<float>(quad.w.dy * y + quad.w.c);
    const auto row_s = static_cast<float>(quad.s.dy * y + quad.s.c);
    const auto row_t = static_cast<float>(quad.t.dy * y + quad.t.c);
    float* z_row = band.inv_depth + rowOffset(y);
    std::uint8_t* g_row = band.grey + rowOffset(y);
    const auto sample = [&](int x, std::size_t li, float wz) {
      const auto xf = static_cast<float>(x);
      const float inv = scale[li] / wz;
      const int si = floorToInt((row_s + sx * xf) * inv);
      const int ti = floorToInt((row_t + tx * xf) * inv);
      const int lg = log2_size[li];
      const int mask = (1 << lg) - 1;
      const int texel = level[li][Texture::blockedIndex(si & mask, ti & mask, lg)];
      g_row[x] = static_cast<std::uint8_t>((texel * shade_q8 + 128) >> 8);
    };
    // The level is monotonic along a row (1/z is affine in x), so equal levels at both ends of
    // the span hold for all of it.
    const std::size_t first = levelAt(std::max(row_w + wx * static_cast<float>(x_begin), 1e-30f));
    const std::size_t last = levelAt(std::max(row_w + wx * static_cast<float>(x_end - 1), 1e-30f));
    if (first == last) {
      for (int x = x_begin; x < x_end; ++x) {
        const float wz = row_w + wx * static_cast<float>(x);
        if (!(wz > z_row[x])) continue;
        z_row[x] = wz;
        sample(x, first, wz);
      }
    } else {
      for (int x = x_begin; x < x_end; ++x) {
        const float wz = row_w + wx * static_cast<float>(x);
        if (!(wz > z_row[x])) continue;
        z_row[x] = wz;
        sample(x, levelAt(wz), wz);
      }
    }
  });
}

}  // namespace walkvio::sim::detail
