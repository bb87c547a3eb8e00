#include "walkvio/sim/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "walkvio/core/errors.hpp"
#include "walkvio/sim/render_raster.hpp"

namespace walkvio::sim {
namespace {

void validate(const RenderConfig& config) {
  const auto fail = [](const std::string& what) { throw InvalidArgument("RenderConfig: " + what); };
  if (config.supersample < 1 || config.supersample > 4) fail("supersample must be in [1, 4]");
  if (!(config.ambient >= 0.0 && config.ambient <= 1.0)) fail("ambient must be in [0, 1]");
  if (!(config.sun_direction_world.norm() > 0.0)) fail("sun_direction_world must be non-zero");
  if (!(config.near_m > 0.0)) fail("near_m must be positive");
  if (!(config.lod_anisotropy >= 0.0 && config.lod_anisotropy <= 1.0)) fail("lod_anisotropy must be in [0, 1]");
  const auto grey_ok = [](double g) { return g >= 0.0 && g <= 255.0; };
  if (!grey_ok(config.sky_horizon_grey) || !grey_ok(config.sky_zenith_grey)) fail("sky greys must be in [0, 255]");
}

void validate(const PinholeCamera& camera) {
  if (camera.width <= 0 || camera.height <= 0) throw InvalidArgument("PinholeCamera: width and height must be positive");
  if (!(camera.fx > 0.0) || !(camera.fy > 0.0)) throw InvalidArgument("PinholeCamera: fx and fy must be positive");
  if (camera.model != vision::DistortionModel::kNone) {
    throw InvalidArgument("PinholeCamera: the renderer draws undistorted cameras only (model " +
                          vision::toString(camera.model) + ")");
  }
}

/// Sample grid of a camera at ss x its resolution. Sample (x, y) sits at pixel
/// ((x + 0.5) / ss - 0.5, (y + 0.5) / ss - 0.5): ss x ss samples evenly inside each pixel.
detail::SampleGrid sampleGrid(const PinholeCamera& camera, int ss) {
  detail::SampleGrid grid;
  grid.width = camera.width * ss;
  grid.height = camera.height * ss;
  grid.fx = camera.fx * ss;
  grid.fy = camera.fy * ss;
  grid.cx = (camera.cx + 0.5) * ss - 0.5;
  grid.cy = (camera.cy + 0.5) * ss - 0.5;
  return grid;
}

/// One camera pose with its quads set up for drawing, nearest first within a layer (so that few
/// samples are shaded and then overdrawn).
struct View {
  Eigen::Matrix3d R_world_cam;
  std::vector<detail::PreparedQuad> quads;
};

View prepareView(const World& world, const std::vector<int>& shade_q8, const Se3& T_world_cam,
                 const detail::SampleGrid& grid, const detail::RasterSettings& settings) {
  View view;
  view.R_world_cam = T_world_cam.rotation();
  const Eigen::Matrix3d R_cam_world = view.R_world_cam.transpose();
  const Eigen::Vector3d t_cam_world = -(R_cam_world * T_world_cam.translation());
  const Eigen::Vector3d p_world_cam = T_world_cam.translation();
  const std::vector<Quad>& quads = world.quads();
  struct Key {
    int layer;
    double distance2;
    std::size_t index;
    bool operator<(const Key& o) const {
      if (layer != o.layer) return layer < o.layer;
      if (distance2 != o.distance2) return distance2 < o.distance2;
      return index < o.index;
    }
  };
  std::vector<Key> order;
  order.reserve(quads.size());
  for (std::size_t i = 0; i < quads.size(); ++i) {
    const Quad& q = quads[i];
    const Eigen::Vector3d centre = q.corner_world + 0.5 * (q.edge_u_world + q.edge_v_world);
    order.push_back({q.layer, (centre - p_world_cam).squaredNorm(), i});
  }
  std::sort(order.begin(), order.end());
  view.quads.reserve(quads.size());
  for (const Key& key : order) {
    const Quad& quad = quads[key.index];
    const Texture* texture =
        quad.texture >= 0 ? &world.textures()[static_cast<std::size_t>(quad.texture)] : nullptr;
    auto prepared = detail::prepareQuad(quad, texture, shade_q8[key.index], R_cam_world, t_cam_world, grid, settings);
    if (prepared) view.quads.push_back(*prepared);
  }
  return view;
}

/// Sample buffers for bands of up to max_rows sample rows, reused band after band (small enough
/// to stay in cache).
class BandBuffers {
 public:
  BandBuffers(int width, int max_rows)
      : width_(width), grey_(static_cast<std::size_t>(width) * max_rows), inv_depth_(grey_.size()) {}

  /// Rows [row_begin, row_end) with an empty depth buffer.
  detail::SampleBand clearedBand(int row_begin, int row_end) {
    const auto size = static_cast<std::ptrdiff_t>(row_end - row_begin) * width_;
    std::fill(inv_depth_.begin(), inv_depth_.begin() + size, 0.0f);
    return detail::SampleBand{row_begin, row_end, width_, grey_.data(), inv_depth_.data()};
  }

 private:
  int width_;
  std::vector<std::uint8_t> grey_;
  std::vector<float> inv_depth_;
};

void drawBand(const View& view, detail::SampleBand& band) {
  for (const detail::PreparedQuad& quad : view.quads) {
    if (quad.row_begin < band.row_end && quad.row_end > band.row_begin) detail::drawQuad(quad, band);
  }
}

/// Sky grey on every sample of the band nothing was drawn on, from the elevation of its ray.
void fillSky(const Eigen::Matrix3d& R_world_cam, const RenderConfig& config, const detail::SampleGrid& grid,
             detail::SampleBand& band) {
  const Eigen::Vector3d step = R_world_cam.col(0) / grid.fx;
  const double range = config.sky_zenith_grey - config.sky_horizon_grey;
  for (int y = band.row_begin; y < band.row_end; ++y) {
    const Eigen::Vector3d row_start = R_world_cam * Eigen::Vector3d(-grid.cx / grid.fx, (y - grid.cy) / grid.fy, 1.0);
    const auto offset = static_cast<std::ptrdiff_t>(y - band.row_begin) * band.width;
    const float* z_row = band.inv_depth + offset;
    std::uint8_t* g_row = band.grey + offset;
    for (int x = 0; x < band.width; ++x) {
      if (z_row[x] != 0.0f) continue;
      const Eigen::Vector3d d = row_start + static_cast<double>(x) * step;
      const double sin_elevation = std::max(0.0, d.z() / d.norm());
      g_row[x] = static_cast<std::uint8_t>(config.sky_horizon_grey + range * sin_elevation + 0.5);
    }
  }
}

/// Image rows per band.
constexpr int kBandRows = 16;

}  // namespace

Renderer::Renderer(const World& world, const RenderConfig& config) : world_(&world), config_(config) {
  validate(config_);
  const Eigen::Vector3d sun = config_.sun_direction_world.normalized();
  shade_q8_.reserve(world.quads().size());
  for (const Quad& quad : world.quads()) {
    const double shade = config_.ambient + (1.0 - config_.ambient) * std::max(0.0, quad.normal().dot(sun));
    shade_q8_.push_back(static_cast<int>(std::clamp(std::lround(256.0 * shade), 0L, 256L)));
  }
}

cv::Mat Renderer::render(const std::vector<Se3>& T_world_cam_over_exposure, const PinholeCamera& camera) const {
  if (T_world_cam_over_exposure.empty()) throw InvalidArgument("Renderer::render: no camera pose given");
  validate(camera);
  const int ss = config_.supersample;
  const detail::SampleGrid grid = sampleGrid(camera, ss);
  const detail::RasterSettings settings{config_.near_m, config_.lod_bias, config_.lod_anisotropy};
  std::vector<View> views;
  views.reserve(T_world_cam_over_exposure.size());
  for (const Se3& T_world_cam : T_world_cam_over_exposure) {
    views.push_back(prepareView(*world_, shade_q8_, T_world_cam, grid, settings));
  }
  BandBuffers buffers(grid.width, kBandRows * ss);
  std::vector<std::uint32_t> sum(static_cast<std::size_t>(kBandRows) * static_cast<std::size_t>(camera.width));
  const auto samples = static_cast<std::uint32_t>(ss * ss) * static_cast<std::uint32_t>(views.size());
  cv::Mat image(camera.height, camera.width, CV_8UC1);
  for (int v0 = 0; v0 < camera.height; v0 += kBandRows) {
    const int v1 = std::min(camera.height, v0 + kBandRows);
    std::fill(sum.begin(), sum.end(), 0u);
    for (const View& view : views) {
      detail::SampleBand band = buffers.clearedBand(v0 * ss, v1 * ss);
      drawBand(view, band);
      fillSky(view.R_world_cam, config_, grid, band);
      // Box filter: each pixel sums its ss x ss samples (of every pose).
      for (int y = band.row_begin; y < band.row_end; ++y) {
        const std::uint8_t* g_row = band.grey + static_cast<std::ptrdiff_t>(y - band.row_begin) * band.width;
        std::uint32_t* s_row = sum.data() + static_cast<std::ptrdiff_t>(y / ss - v0) * camera.width;
        for (int u = 0; u < camera.width; ++u) {
          std::uint32_t acc = 0;
          for (int j = 0; j < ss; ++j) acc += g_row[u * ss + j];
          s_row[u] += acc;
        }
      }
    }
    for (int v = v0; v < v1; ++v) {
      auto* out = image.ptr<std::uint8_t>(v);
      const std::uint32_t* s_row = sum.data() + static_cast<std::ptrdiff_t>(v - v0) * camera.width;
      for (int u = 0; u < camera.width; ++u) out[u] = static_cast<std::uint8_t>((s_row[u] + samples / 2) / samples);
    }
  }
  return image;
}

cv::Mat Renderer::renderDepth(const Se3& T_world_cam, const PinholeCamera& camera) const {
  validate(camera);
  const detail::SampleGrid grid = sampleGrid(camera, 1);
  const detail::RasterSettings settings{config_.near_m, config_.lod_bias, config_.lod_anisotropy};
  const View view = prepareView(*world_, shade_q8_, T_world_cam, grid, settings);
  BandBuffers buffers(grid.width, kBandRows);
  cv::Mat depth(camera.height, camera.width, CV_32FC1);
  for (int v0 = 0; v0 < camera.height; v0 += kBandRows) {
    detail::SampleBand band = buffers.clearedBand(v0, std::min(camera.height, v0 + kBandRows));
    drawBand(view, band);
    for (int v = band.row_begin; v < band.row_end; ++v) {
      auto* out = depth.ptr<float>(v);
      const float* w_row = band.inv_depth + static_cast<std::ptrdiff_t>(v - v0) * band.width;
      for (int u = 0; u < camera.width; ++u) out[u] = w_row[u] > 0.0f ? 1.0f / w_row[u] : 0.0f;
    }
  }
  return depth;
}

std::optional<Eigen::Vector3d> Renderer::castRay(const Se3& T_world_cam, const PinholeCamera& camera,
                                                 const Eigen::Vector2d& pixel) const {
  validate(camera);
  // Ray through the pixel, scaled to z = 1: (x, y, 1) with (x, y) = ((u - cx) / fx, (v - cy) / fy).
  const std::optional<Eigen::Vector2d> xy = vision::CameraModel(camera).pixelToNormalized(pixel);
  if (!xy) return std::nullopt;
  const Eigen::Vector3d direction_world = T_world_cam.rotation() * xy->homogeneous();
  const auto hit = world_->intersect(T_world_cam.translation(), direction_world);
  if (!hit) return std::nullopt;
  return T_world_cam.translation() + hit->distance_m * direction_world.normalized();
}

}  // namespace walkvio::sim
