#pragma once
// Planar reference paths of the simulated datasets, parametrized by arc
// length s [m]. A lap is a list of curvature segments; on each, the curvature blends from
// kappa_start to kappa_end by a quintic smootherstep S(u), u = (s - s_seg) / L_seg:
//
//   kappa(s) = k0 + (k1 - k0) S(u),   heading(s) = heading_seg + L (k0 u + (k1 - k0) IS(u)),
//   IS(u) = u^6 - 3u^5 + 5u^4/2 (the integral of S),   p'(s) = (cos heading, sin heading).
//
// Curvature is C1 in s, so the body's angular rate and centripetal acceleration are continuous.
// Positions are integrated once (5-point Gauss-Legendre per 5 mm cell) and stored at knots with
// p, p', p''; between knots a quintic Hermite interpolant is evaluated, so p(s) is C2 and its
// derivatives are the exact derivatives of what is evaluated. Paths are closed: after each lap the
// position repeats and the heading advances by the lap's total turn.
//
// Shapes (centred at the origin, counter-clockwise unless noted):
//   square:   edges on |x| = side/2 or |y| = side/2, rounded corners; starts at (0, -side/2)
//             heading +x.
//   circle:   radius R about the origin; starts at (0, -R) heading +x.
//   figure-8: two lobes of radius R centred on the x axis, joined by straights that cross at the
//             origin with headings +-crossing_heading; starts at the origin, right lobe first
//             (clockwise), then the left lobe (counter-clockwise).

#include <Eigen/Core>
#include <string_view>
#include <vector>

namespace walkvio::sim {

enum class PathShape { kSquare, kCircle, kFigure8 };

/// "square" | "circle" | "figure8" (also "figure-8"); throws walkvio::InvalidArgument otherwise.
PathShape parsePathShape(std::string_view name);
/// The name parsePathShape accepts for `shape`.
std::string_view pathShapeName(PathShape shape);

struct PathConfig {
  PathShape shape = PathShape::kSquare;
  double speed_m_s = 0.4;               ///< commanded cruise speed along the path
  double stand_s = 1.0;                 ///< standing still at the start, all feet down
  double ramp_s = 2.0;                  ///< smootherstep speed ramp from 0 to speed_m_s
  double square_side_m = 6.0;           ///< distance between opposite straight edges
  double square_corner_radius_m = 0.6;  ///< radius of the corner arcs
  double circle_radius_m = 3.8;
  double figure8_lobe_radius_m = 1.9;
  double figure8_crossing_heading_rad = 1.0471975511965976;  ///< 60 deg from the lobe axis
  double curvature_ramp_m = 0.4;  ///< length of each curvature blend into/out of a turn
};

/// A point of the path and its arc-length derivatives.
struct PathPoint {
  Eigen::Vector2d p_world_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d dp_ds = Eigen::Vector2d::Zero();    ///< unit tangent
  Eigen::Vector2d d2p_ds2 = Eigen::Vector2d::Zero();  ///< curvature * left normal
  double heading_rad = 0.0;                           ///< tangent direction from world +x
  double curvature_1_m = 0.0;                         ///< d heading / ds
  double dcurvature_ds_1_m2 = 0.0;                    ///< d2 heading / ds2
};

struct CurvatureSegment {
  double length_m = 0.0;
  double kappa_start_1_m = 0.0;
  double kappa_end_1_m = 0.0;
};

class Path {
 public:
  /// Builds one lap of config.shape; throws walkvio::InvalidArgument for sizes that do not fit
  /// (a corner larger than the square, non-positive radii, ...).
  explicit Path(const PathConfig& config);

  /// The path at arc length s_m >= 0 (laps repeat).
  PathPoint at(double s_m) const;

  double lapLengthM() const { return lap_length_m_; }
  /// Heading change over one lap [rad]: 2 pi for square and circle, 0 for the figure-8.
  double lapTurnRad() const { return lap_turn_rad_; }

 private:
  struct SegmentStart {
    double s_m, heading_rad;
  };
  /// Heading, curvature and its derivative at lap arc length s in [0, lap_length].
  void headingAt(double s_lap, double* heading, double* kappa, double* dkappa) const;
  void buildTable();
  /// Rounded square: half edge, four (corner, edge) pairs, starting mid-edge at (0, -side/2).
  void buildSquare(const PathConfig& config);
  /// Figure eight: two lobes joined by straights that cross at the origin with heading alpha.
  void buildFigure8(const PathConfig& config);
  /// Start arc length and heading of every segment, the lap length and the lap turn.
  void indexSegments();

  std::vector<CurvatureSegment> segments_;
  std::vector<SegmentStart> starts_;
  Eigen::Vector2d p_start_ = Eigen::Vector2d::Zero();
  double heading_start_rad_ = 0.0;
  double lap_length_m_ = 0.0;
  double lap_turn_rad_ = 0.0;
  // Knots of the quintic Hermite interpolant, spacing knot_step_m_.
  double knot_step_m_ = 0.0;
  std::vector<Eigen::Vector2d> knot_p_, knot_dp_, knot_ddp_;
};

}  // namespace walkvio::sim
