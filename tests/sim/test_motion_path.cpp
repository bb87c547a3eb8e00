// Paths and the speed profile: unit speed, closure, shape geometry, bounds, lengths, analytic
// derivatives against central differences.

#include <gtest/gtest.h>

#include <cmath>

#include "test_motion_support.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/core/math.hpp"
#include "walkvio/sim/path.hpp"
#include "walkvio/sim/path_timing.hpp"

namespace walkvio::sim {
namespace {

using testing::pathOf;

TEST(MotionPath, ParsesShapeNames) {
  EXPECT_EQ(parsePathShape("square"), PathShape::kSquare);
  EXPECT_EQ(parsePathShape("circle"), PathShape::kCircle);
  EXPECT_EQ(parsePathShape("figure8"), PathShape::kFigure8);
  EXPECT_EQ(parsePathShape(pathShapeName(PathShape::kFigure8)), PathShape::kFigure8);
  EXPECT_THROW(parsePathShape("triangle"), InvalidArgument);
}

// Every shape: unit tangent, heading along the tangent, derivatives of the interpolant equal to
// central differences, the lap closes, and the path stays inside |x|, |y| <= 4.5 m.
TEST(MotionPath, ShapesAreUnitSpeedClosedAndInBounds) {
  for (const PathShape s : {PathShape::kSquare, PathShape::kCircle, PathShape::kFigure8}) {
    const Path path(pathOf(s));
    const double L = path.lapLengthM();
    EXPECT_LT((path.at(0.0).p_world_m - path.at(L).p_world_m).norm(), 1e-9);
    double max_abs = 0.0;
    constexpr double h = 1e-5;
    for (double x = 0.003; x < L; x += 0.0137) {
      const PathPoint p = path.at(x);
      max_abs = std::max(max_abs, p.p_world_m.cwiseAbs().maxCoeff());
      // Quintic Hermite on 5 mm knots: the tangent's length and direction err by < 1e-10.
      ASSERT_NEAR(p.dp_ds.norm(), 1.0, 1e-9) << pathShapeName(s) << " s=" << x;
      const double tangent_heading = std::atan2(p.dp_ds.y(), p.dp_ds.x());
      ASSERT_NEAR(std::remainder(tangent_heading - p.heading_rad, 2.0 * kPi), 0.0, 1e-9);
      // p'' of the interpolant vs kappa n: the quintic Hermite's second-derivative error on 5 mm
      // knots, ~h^4 |p^(6)| with kappa'''' ~ 2e4 on 0.4 m ramps, is ~1e-7.
      ASSERT_NEAR((p.d2p_ds2 - p.curvature_1_m * Eigen::Vector2d(-p.dp_ds.y(), p.dp_ds.x())).norm(),
                  0.0, 1e-6);
      // Central differences (h = 1e-5 m): truncation h^2/6 times the next derivative, which is at
      // most ~1e3 (kappa'''), so < 2e-8; rounding eps |heading| / h ~ 1e-9.
      const PathPoint a = path.at(x - h), b = path.at(x + h);
      ASSERT_LT(((b.p_world_m - a.p_world_m) / (2 * h) - p.dp_ds).norm(), 1e-7);
      ASSERT_LT(((b.dp_ds - a.dp_ds) / (2 * h) - p.d2p_ds2).norm(), 1e-6);
      ASSERT_NEAR((b.heading_rad - a.heading_rad) / (2 * h), p.curvature_1_m, 1e-7);
      ASSERT_NEAR((b.curvature_1_m - a.curvature_1_m) / (2 * h), p.dcurvature_ds_1_m2, 1e-6);
    }
    EXPECT_LE(max_abs, 4.5) << pathShapeName(s);
  }
}

TEST(MotionPath, SquareHasStraightEdgesOnTheSquare) {
  const PathConfig c = pathOf(PathShape::kSquare);
  const Path path(c);
  EXPECT_NEAR(path.lapTurnRad(), 2.0 * kPi, 1e-12);
  int on_edge = 0;
  for (double x = 0.0; x < path.lapLengthM(); x += 0.01) {
    const PathPoint p = path.at(x);
    if (p.curvature_1_m == 0.0) {
      ASSERT_NEAR(p.p_world_m.cwiseAbs().maxCoeff(), 0.5 * c.square_side_m, 1e-9);
      ++on_edge;
    } else {
      EXPECT_LT(p.p_world_m.cwiseAbs().maxCoeff(), 0.5 * c.square_side_m + 1e-9);
    }
  }
  // Straight edges take most of the lap: 4 (6 - 2 * 0.6 - ...) of ~23 m.
  EXPECT_GT(on_edge * 0.01, 17.0);
  // Rounded corners make the lap shorter than the perimeter 4 * side, longer than the inner one.
  EXPECT_LT(path.lapLengthM(), 4.0 * c.square_side_m);
  EXPECT_GT(path.lapLengthM(), 4.0 * (c.square_side_m - 2.0 * c.square_corner_radius_m));
  EXPECT_NEAR(path.at(0.0).p_world_m.y(), -3.0, 1e-12);
}

TEST(MotionPath, CircleHasItsRadius) {
  const Path path(pathOf(PathShape::kCircle));
  EXPECT_NEAR(path.lapLengthM(), 2.0 * kPi * 3.8, 1e-12);
  for (double x = 0.0; x < 30.0; x += 0.05) {
    ASSERT_NEAR(path.at(x).p_world_m.norm(), 3.8, 1e-9);
  }
}

TEST(MotionPath, FigureEightCrossesAtTheOriginWithTwoLobes) {
  const PathConfig c = pathOf(PathShape::kFigure8);
  const Path path(c);
  const double L = path.lapLengthM();
  EXPECT_NEAR(path.lapTurnRad(), 0.0, 1e-12);
  EXPECT_LT(path.at(0.5 * L).p_world_m.norm(), 1e-9);  // the half lap is back at the crossing
  // After the clockwise right lobe the heading is alpha - (pi + 2 alpha).
  EXPECT_NEAR(path.at(0.5 * L).heading_rad, -kPi - c.figure8_crossing_heading_rad, 1e-9);
  double min_x = 0.0, max_x = 0.0;
  for (double x = 0.0; x < L; x += 0.01) {
    const Eigen::Vector2d p = path.at(x).p_world_m;
    min_x = std::min(min_x, p.x());
    max_x = std::max(max_x, p.x());
  }
  EXPECT_NEAR(max_x, -min_x, 1e-4);  // mirror-symmetric lobes (1 cm sampling misses ~1e-5)
  // Each lobe spans about two lobe radii.
  EXPECT_GT(max_x, 2.0 * c.figure8_lobe_radius_m);
  EXPECT_LT(max_x, 4.5);
  // Lap: two lobes of (pi + 2 alpha) R plus ramps and the crossing straights.
  EXPECT_GT(L, 2.0 * (kPi + 2.0 * c.figure8_crossing_heading_rad) * c.figure8_lobe_radius_m);
  EXPECT_LT(L, 25.0);
}

TEST(MotionPath, RejectsSizesThatDoNotFit) {
  PathConfig c = pathOf(PathShape::kSquare);
  c.square_corner_radius_m = 3.5;
  EXPECT_THROW(Path{c}, InvalidArgument);
  c = pathOf(PathShape::kCircle);
  c.circle_radius_m = -1.0;
  EXPECT_THROW(Path{c}, InvalidArgument);
  c = pathOf(PathShape::kFigure8);
  c.figure8_crossing_heading_rad = 2.0;
  EXPECT_THROW(Path{c}, InvalidArgument);
}

TEST(MotionPathTiming, StandsRampsAndCruises) {
  const PathTiming timing(0.4, 1.0, 2.0);
  EXPECT_EQ(timing.arcLength(0.5).v, 0.0);
  EXPECT_EQ(timing.arcLength(1.0).d, 0.0);
  // The smootherstep ramp covers half the distance of cruising for its duration.
  EXPECT_NEAR(timing.arcLength(3.0).v, 0.4, 1e-15);
  EXPECT_NEAR(timing.arcLength(60.0).v, 0.4 * (60.0 - 1.0 - 1.0), 1e-12);
  EXPECT_NEAR(timing.arcLength(3.0).d, 0.4, 1e-15);
  // Derivatives against central differences (h = 1e-5 s, truncation ~h^2 |s''''| < 1e-9).
  constexpr double h = 1e-5;
  for (double t = 0.9; t < 3.2; t += 0.0173) {
    const Jet s = timing.arcLength(t), v = timing.speed(t);
    ASSERT_NEAR((timing.arcLength(t + h).v - timing.arcLength(t - h).v) / (2 * h), s.d, 1e-9);
    ASSERT_NEAR((timing.arcLength(t + h).d - timing.arcLength(t - h).d) / (2 * h), s.dd, 1e-8);
    ASSERT_EQ(v.v, s.d);
    ASSERT_EQ(v.d, s.dd);
    ASSERT_NEAR((timing.speed(t + h).d - timing.speed(t - h).d) / (2 * h), v.dd, 1e-7);
  }
  EXPECT_THROW(PathTiming(-1.0, 1.0, 1.0), InvalidArgument);
}

}  // namespace
}  // namespace walkvio::sim
