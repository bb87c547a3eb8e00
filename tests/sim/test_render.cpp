#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "test_render_paths.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/sim/render.hpp"
#include "walkvio/sim/world.hpp"

namespace walkvio::sim {
namespace {

using testing::circlePoses;
using testing::figure8Poses;
using testing::forwardCamera;
using testing::squarePoses;

double meanAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  return cv::mean(diff)[0];
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

TEST(Render, SameSeedGivesIdenticalBytesOtherSeedAnotherWorld) {
  const World a = World::generate(WorldConfig{}, 11);
  const World b = World::generate(WorldConfig{}, 11);
  const World c = World::generate(WorldConfig{}, 12);
  const Se3 pose = forwardCamera(3.0, 0.0, kPi / 2.0);
  const PinholeCamera camera;
  const cv::Mat image_a = Renderer(a, RenderConfig{}).render({pose}, camera);
  const cv::Mat image_b = Renderer(b, RenderConfig{}).render({pose}, camera);
  const cv::Mat image_c = Renderer(c, RenderConfig{}).render({pose}, camera);
  EXPECT_TRUE(identical(image_a, image_b));
  // Another seed moves obstacles and redraws every texture: most of the image changes.
  EXPECT_GT(meanAbsDiff(image_a, image_c), 10.0);
  ASSERT_EQ(a.quads().size(), b.quads().size());
  for (std::size_t i = 0; i < a.quads().size(); ++i) {
    EXPECT_EQ(a.quads()[i].corner_world, b.quads()[i].corner_world);
    EXPECT_EQ(a.quads()[i].texture, b.quads()[i].texture);
  }
}

TEST(Render, ImagesRenderedOnTwoThreadsEqualSequentialOnes) {
  const World world = World::generate(WorldConfig{}, 3);
  const Renderer renderer(world, RenderConfig{});
  const PinholeCamera camera;
  const std::vector<Se3> poses = circlePoses(2);
  cv::Mat parallel_0, parallel_1;
  std::thread t0([&] { parallel_0 = renderer.render({poses[0]}, camera); });
  std::thread t1([&] { parallel_1 = renderer.render({poses[1]}, camera); });
  t0.join();
  t1.join();
  EXPECT_TRUE(identical(parallel_0, renderer.render({poses[0]}, camera)));
  EXPECT_TRUE(identical(parallel_1, renderer.render({poses[1]}, camera)));
}

TEST(Render, CastRayReturnsAKnownPointAndItsRenderedDepth) {
  // Walls and the corner walls only, so nothing stands between a wall and a camera 1.5 m in
  // front of it.
  WorldConfig config;
  config.num_boxes = 0;
  config.num_pillars = 0;
  config.posters_per_wall = 0;
  const World world = World::generate(config, 5);
  const Renderer renderer(world, RenderConfig{});
  // Principal point on a pixel centre so the optical axis passes through pixel (320, 240).
  PinholeCamera camera;
  camera.cx = 320.0;
  camera.cy = 240.0;
  // Look straight at a wall panel from 1.5 m in front of it.
  const Quad& panel = *std::find_if(world.quads().begin(), world.quads().end(), [](const Quad& q) {
    return q.texture >= 0 && std::abs(q.normal().z()) < 1e-9 && q.edge_u_world.norm() > 1.5 &&
           q.edge_v_world.norm() > 2.5;
  });
  const Eigen::Vector3d p_world = panel.corner_world + 0.5 * panel.edge_u_world + 0.25 * panel.edge_v_world;
  const Eigen::Vector3d n = panel.normal();
  const Eigen::Vector3d p_world_cam = p_world + 1.5 * n;
  const double yaw = std::atan2(-n.y(), -n.x());
  const Se3 T_world_cam = forwardCamera(p_world_cam.x(), p_world_cam.y(), yaw, p_world_cam.z(), 0.0);
  const auto hit = renderer.castRay(T_world_cam, camera, Eigen::Vector2d(320.0, 240.0));
  ASSERT_TRUE(hit.has_value());
  EXPECT_LT((*hit - p_world).norm(), 1e-9);
  const cv::Mat depth = renderer.renderDepth(T_world_cam, camera);
  EXPECT_NEAR(depth.at<float>(240, 320), (T_world_cam.inverse() * *hit).z(), 1e-4);
}

TEST(Render, CastRayAgreesWithTheRasterisedDepthMap) {
  const World world = World::generate(WorldConfig{}, 5);
  const Renderer renderer(world, RenderConfig{});
  const PinholeCamera camera;
  int checked = 0, agree = 0, sky = 0;
  // The last pose stands 0.2 m from the east wall looking along it: the wall crosses the near
  // plane and is clipped.
  for (const Se3& T_world_cam :
       {squarePoses(4)[1], circlePoses(3)[2], figure8Poses(3)[0], forwardCamera(6.8, 0.0, 1.0, 1.5, 0.0)}) {
    const cv::Mat depth = renderer.renderDepth(T_world_cam, camera);
    const Se3 T_cam_world = T_world_cam.inverse();
    for (int v = 0; v < camera.height; v += 8) {
      for (int u = 0; u < camera.width; u += 8) {
        const auto hit = renderer.castRay(T_world_cam, camera, Eigen::Vector2d(u, v));
        const double rendered = depth.at<float>(v, u);
        ++checked;
        if (!hit) {
          sky += 1;
          agree += rendered == 0.0 ? 1 : 0;
          continue;
        }
        const double cast = (T_cam_world * *hit).z();
        // float 1/z: ~1e-6 relative; both must see the same surface.
        agree += std::abs(rendered - cast) < 1e-4 * cast + 1e-5 ? 1 : 0;
      }
    }
  }
  std::printf("[ castRay  ] %d of %d pixels agree with the depth map (%d sky)\n", agree, checked, sky);
  EXPECT_GT(sky, 100);
  // Only samples exactly on an edge may disagree.
  EXPECT_GE(agree, checked - checked / 200) << agree << " of " << checked;
}

/// Number of Shi-Tomasi corners with the VINS-Fusion front-end settings.
int countCorners(const cv::Mat& image) {
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(image, corners, 150, 0.01, 30);
  return static_cast<int>(corners.size());
}

TEST(Render, ViewsAlongEveryPathShowEnoughCornersForTheFrontEnd) {
  const World world = World::generate(WorldConfig{}, 1);
  const Renderer renderer(world, RenderConfig{});
  const PinholeCamera camera;
  int total = 0, good = 0;
  for (const auto& [name, poses] : {std::pair{"square", squarePoses(20)}, std::pair{"circle", circlePoses(20)},
                                    std::pair{"figure8", figure8Poses(20)}}) {
    int path_good = 0, min_corners = 150;
    for (const Se3& pose : poses) {
      const int corners = countCorners(renderer.render({pose}, camera));
      path_good += corners >= 150 ? 1 : 0;
      min_corners = std::min(min_corners, corners);
    }
    std::printf("[ corners  ] %s: %d of %zu poses with 150 corners (min %d)\n", name, path_good, poses.size(),
                min_corners);
    EXPECT_GE(path_good, static_cast<int>(poses.size()) * 9 / 10) << name;
    total += static_cast<int>(poses.size());
    good += path_good;
  }
  EXPECT_GE(good, total * 95 / 100);
}

TEST(Render, SkyIsSmoothAndCornerFree) {
  const World world = World::generate(WorldConfig{}, 2);
  const Renderer renderer(world, RenderConfig{});
  const PinholeCamera camera;
  // From the yard's centre looking 25 deg up: walls below, sky above.
  const Se3 pose = forwardCamera(0.0, 0.0, 0.3, 0.6, -25.0);
  const cv::Mat image = renderer.render({pose}, camera);
  const cv::Mat depth = renderer.renderDepth(pose, camera);
  cv::Mat sky = depth == 0.0f;
  // Keep sky pixels whose 5x5 neighbourhood is all sky (away from wall and pillar edges).
  cv::erode(sky, sky, cv::Mat::ones(5, 5, CV_8U));
  ASSERT_GT(cv::countNonZero(sky), camera.width * camera.height / 5);
  const RenderConfig config;
  int max_step = 0;
  for (int v = 0; v + 1 < image.rows; ++v) {
    for (int u = 0; u + 1 < image.cols; ++u) {
      if (!sky.at<std::uint8_t>(v, u) || !sky.at<std::uint8_t>(v + 1, u) || !sky.at<std::uint8_t>(v, u + 1)) continue;
      const int g = image.at<std::uint8_t>(v, u);
      EXPECT_GE(g, config.sky_horizon_grey - 0.5);
      EXPECT_LE(g, config.sky_zenith_grey + 0.5);
      max_step = std::max({max_step, std::abs(g - image.at<std::uint8_t>(v + 1, u)),
                           std::abs(g - image.at<std::uint8_t>(v, u + 1))});
    }
  }
  EXPECT_LE(max_step, 1);
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(image, corners, 150, 0.01, 30, sky);
  EXPECT_EQ(corners.size(), 0u);
}

TEST(Render, MotionBlurAveragesThePosesOverTheExposure) {
  const World world = World::generate(WorldConfig{}, 4);
  const Renderer renderer(world, RenderConfig{});
  const PinholeCamera camera;
  const Se3 a = forwardCamera(3.8, 0.0, kPi / 2.0);
  const Se3 b = forwardCamera(3.8, 0.0, kPi / 2.0 + 0.02);  // 1.1 deg: ~8 px of image motion
  const cv::Mat sharp = renderer.render({a}, camera);
  const cv::Mat blurred = renderer.render({a, b}, camera);
  EXPECT_TRUE(identical(renderer.render({a, a}, camera), sharp));
  EXPECT_GT(meanAbsDiff(sharp, blurred), 2.0);
  EXPECT_GT(meanAbsDiff(renderer.render({b}, camera), blurred), 2.0);
  // Blur removes horizontal detail: less energy in horizontal gradients.
  const auto gradientEnergy = [](const cv::Mat& image) {
    cv::Mat dx;
    cv::Sobel(image, dx, CV_32F, 1, 0);
    return cv::norm(dx, cv::NORM_L2SQR);
  };
  EXPECT_LT(gradientEnergy(blurred), 0.8 * gradientEnergy(sharp));
  EXPECT_THROW(renderer.render({}, camera), InvalidArgument);
}

TEST(Render, SupersamplingConvergesToTheAreaAveragedImage) {
  const World world = World::generate(WorldConfig{}, 6);
  const PinholeCamera camera;
  const Se3 pose = circlePoses(5)[1];
  RenderConfig config;
  config.supersample = 4;
  const cv::Mat reference = Renderer(world, config).render({pose}, camera);
  config.supersample = 2;
  const double error_2 = meanAbsDiff(Renderer(world, config).render({pose}, camera), reference);
  config.supersample = 1;
  const double error_1 = meanAbsDiff(Renderer(world, config).render({pose}, camera), reference);
  std::printf("[ aa       ] mean |error| to 4x4 supersampling: %.3f (1x1), %.3f (2x2)\n", error_1, error_2);
  EXPECT_LT(error_2, 0.7 * error_1);
}

TEST(Render, PlainGroundIsUniformAndThePathAreaIsFree) {
  WorldConfig config;
  config.ground_plain_fraction = 1.0;
  const World world = World::generate(config, 8);
  const Renderer renderer(world, RenderConfig{});
  const PinholeCamera camera;
  // Looking down at the ground in the middle of the yard: plain ground only.
  const cv::Mat image = renderer.render({forwardCamera(0.0, 0.0, 0.0, 0.6, 60.0)}, camera);
  double min_grey = 0.0, max_grey = 0.0;
  cv::minMaxLoc(image, &min_grey, &max_grey);
  EXPECT_EQ(min_grey, max_grey);
  // No obstacle reaches into the path area |x|, |y| <= 4.5 m above the ground.
  for (const Quad& quad : world.quads()) {
    for (const double a : {0.0, 1.0}) {
      for (const double b : {0.0, 1.0}) {
        const Eigen::Vector3d p = quad.corner_world + a * quad.edge_u_world + b * quad.edge_v_world;
        if (p.z() > 0.01) {
          EXPECT_GT(std::max(std::abs(p.x()), std::abs(p.y())), 4.5);
        }
      }
    }
  }
}

TEST(Render, GroundPlainFractionControlsTheTexturedPatches) {
  WorldConfig config;
  const auto patches = [&](double plain_fraction) {
    config.ground_plain_fraction = plain_fraction;
    const World world = World::generate(config, 9);
    return std::count_if(world.quads().begin(), world.quads().end(), [](const Quad& q) {
      return q.texture >= 0 && q.normal().z() > 0.99 && q.corner_world.z() < 0.01;
    });
  };
  const long cells = std::lround(2.0 * config.yard_half_size_m / config.ground_cell_m);
  EXPECT_EQ(patches(0.0), cells * cells);
  EXPECT_EQ(patches(1.0), 0);
  const double fraction = 1.0 - static_cast<double>(patches(0.35)) / static_cast<double>(cells * cells);
  EXPECT_NEAR(fraction, 0.35, 0.12);
}

}  // namespace
}  // namespace walkvio::sim
