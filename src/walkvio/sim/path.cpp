#include "walkvio/sim/path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/math.hpp"

namespace walkvio::sim {

namespace {

// Knot spacing of the position table [m]; the quintic Hermite error at this spacing is far below
// 1e-12 m for the curvatures used here.
constexpr double kKnotStepM = 0.005;
// Closure tolerance of a lap [m]: each shape closes by construction, so this only guards bugs.
constexpr double kClosureTolM = 1e-9;

// 5-point Gauss-Legendre on [-1, 1] (exact for polynomials of degree 9).
constexpr std::array<double, 5> kGlNodes{0.0, -0.5384693101056831, 0.5384693101056831,
                                         -0.9061798459386640, 0.9061798459386640};
constexpr std::array<double, 5> kGlWeights{0.5688888888888889, 0.4786286704993665,
                                           0.4786286704993665, 0.2369268850561891,
                                           0.2369268850561891};

/// Heading at distance x into segment g that starts with heading heading0.
double segmentHeading(const CurvatureSegment& g, double heading0, double x) {
  const double length = g.length_m;
  const double u = std::clamp(x / length, 0.0, 1.0);
  const double integral_s = u * u * u * u * (2.5 - 3.0 * u + u * u);
  return heading0 +
         length * (g.kappa_start_1_m * u + (g.kappa_end_1_m - g.kappa_start_1_m) * integral_s);
}

/// Integral of (cos, sin)(heading(x)) over [x0, x1] of one segment (Gauss-Legendre in cells).
Eigen::Vector2d integrateSegment(const CurvatureSegment& g, double heading0, double x0, double x1) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const int cells = std::max(1, static_cast<int>(std::ceil((x1 - x0) / kKnotStepM)));
  const double h = (x1 - x0) / cells;
  for (int c = 0; c < cells; ++c) {
    const double mid = x0 + (c + 0.5) * h;
    for (std::size_t k = 0; k < kGlNodes.size(); ++k) {
      const double th = segmentHeading(g, heading0, mid + 0.5 * h * kGlNodes[k]);
      sum += 0.5 * h * kGlWeights[k] * Eigen::Vector2d(std::cos(th), std::sin(th));
    }
  }
  return sum;
}

/// Displacement along a list of segments starting with heading heading0.
Eigen::Vector2d displacement(const std::vector<CurvatureSegment>& segments, double heading0) {
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  double heading = heading0;
  for (const auto& g : segments) {
    d += integrateSegment(g, heading, 0.0, g.length_m);
    heading = segmentHeading(g, heading, g.length_m);
  }
  return d;
}

/// A turn by `angle_rad` (> 0 left, < 0 right) on an arc of `radius_m`, blended in and out over
/// ramp_m each (shortened if the turn is too short for two full ramps).
std::vector<CurvatureSegment> turn(double angle_rad, double radius_m, double ramp_m) {
  const double kappa = (angle_rad > 0.0 ? 1.0 : -1.0) / radius_m;
  const double arc = std::abs(angle_rad) * radius_m;  // = hold + ramp (two half-weight ramps)
  const double ramp = std::min(ramp_m, arc);
  std::vector<CurvatureSegment> out;
  if (ramp > 0.0) out.push_back({ramp, 0.0, kappa});
  if (arc - ramp > 0.0) out.push_back({arc - ramp, kappa, kappa});
  if (ramp > 0.0) out.push_back({ramp, kappa, 0.0});
  return out;
}

void append(std::vector<CurvatureSegment>* to, const std::vector<CurvatureSegment>& from) {
  to->insert(to->end(), from.begin(), from.end());
}

void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InvalidArgument(std::string("path: ") + name + " must be positive and finite, got " +
                          std::to_string(value));
  }
}

}  // namespace

PathShape parsePathShape(std::string_view name) {
  if (name == "square") return PathShape::kSquare;
  if (name == "circle") return PathShape::kCircle;
  if (name == "figure8" || name == "figure-8") return PathShape::kFigure8;
  throw InvalidArgument("unknown path shape '" + std::string(name) +
                        "' (expected square, circle or figure8)");
}

std::string_view pathShapeName(PathShape shape) {
  switch (shape) {
    case PathShape::kSquare:
      return "square";
    case PathShape::kCircle:
      return "circle";
    case PathShape::kFigure8:
      return "figure8";
  }
  return "square";
}

Path::Path(const PathConfig& config) {
  if (!(config.curvature_ramp_m >= 0.0)) {
    throw InvalidArgument("path: curvature_ramp_m must be >= 0");
  }
  switch (config.shape) {
    case PathShape::kSquare:
      buildSquare(config);
      break;
    case PathShape::kCircle: {
      requirePositive(config.circle_radius_m, "circle_radius_m");
      const double kappa = 1.0 / config.circle_radius_m;
      segments_.push_back({2.0 * kPi * config.circle_radius_m, kappa, kappa});
      p_start_ = Eigen::Vector2d(0.0, -config.circle_radius_m);
      heading_start_rad_ = 0.0;
      break;
    }
    case PathShape::kFigure8:
      buildFigure8(config);
      break;
  }
  indexSegments();
  buildTable();
  if ((knot_p_.back() - knot_p_.front()).norm() > kClosureTolM) {
    throw InvalidArgument("path: lap does not close (internal error)");
  }
}

void Path::buildSquare(const PathConfig& config) {
  requirePositive(config.square_side_m, "square_side_m");
  requirePositive(config.square_corner_radius_m, "square_corner_radius_m");
  const auto corner = turn(kPi / 2.0, config.square_corner_radius_m, config.curvature_ramp_m);
  // A symmetric 90 deg turn from heading 0 moves by (d, d); the straight from the middle of an
  // edge to the corner's start is then side/2 - d.
  const double d = displacement(corner, 0.0).x();
  const double half_edge = 0.5 * config.square_side_m - d;
  if (!(half_edge > 0.0)) {
    throw InvalidArgument("path: square corner radius too large for the side length");
  }
  segments_.push_back({half_edge, 0.0, 0.0});
  for (int c = 0; c < 4; ++c) {
    append(&segments_, corner);
    segments_.push_back({c < 3 ? 2.0 * half_edge : half_edge, 0.0, 0.0});
  }
  p_start_ = Eigen::Vector2d(0.0, -0.5 * config.square_side_m);
  heading_start_rad_ = 0.0;
}

void Path::buildFigure8(const PathConfig& config) {
  requirePositive(config.figure8_lobe_radius_m, "figure8_lobe_radius_m");
  const double alpha = config.figure8_crossing_heading_rad;
  if (!(alpha > 0.0 && alpha < kPi / 2.0)) {
    throw InvalidArgument("path: figure8_crossing_heading_rad must be in (0, pi/2)");
  }
  // Each lobe turns by pi + 2 alpha. A symmetric lobe entered with heading alpha has its chord
  // along the mid heading -pi/2; the crossing straights (length L, halves on either side of
  // the origin) close the lobe when L sin(alpha) equals the chord length.
  const double lobe_turn = kPi + 2.0 * alpha;
  const auto right = turn(-lobe_turn, config.figure8_lobe_radius_m, config.curvature_ramp_m);
  const auto left = turn(lobe_turn, config.figure8_lobe_radius_m, config.curvature_ramp_m);
  const double chord = displacement(right, alpha).norm();
  const double straight = chord / std::sin(alpha);
  segments_.push_back({0.5 * straight, 0.0, 0.0});
  append(&segments_, right);
  segments_.push_back({straight, 0.0, 0.0});
  append(&segments_, left);
  segments_.push_back({0.5 * straight, 0.0, 0.0});
  p_start_ = Eigen::Vector2d::Zero();
  heading_start_rad_ = alpha;
}

void Path::indexSegments() {
  double s = 0.0;
  double heading = heading_start_rad_;
  for (const auto& g : segments_) {
    starts_.push_back({s, heading});
    s += g.length_m;
    heading = segmentHeading(g, heading, g.length_m);
  }
  lap_length_m_ = s;
  lap_turn_rad_ = heading - heading_start_rad_;
}

void Path::headingAt(double s_lap, double* heading, double* kappa, double* dkappa) const {
  // Last segment whose start is <= s_lap.
  auto it = std::upper_bound(starts_.begin(), starts_.end(), s_lap,
                             [](double s, const SegmentStart& st) { return s < st.s_m; });
  const std::size_t i =
      it == starts_.begin() ? 0 : static_cast<std::size_t>(it - starts_.begin()) - 1;
  const CurvatureSegment& g = segments_[i];
  const double x = s_lap - starts_[i].s_m;
  const double u = std::clamp(x / g.length_m, 0.0, 1.0);
  const double u2 = u * u;
  const double dk = g.kappa_end_1_m - g.kappa_start_1_m;
  *heading = segmentHeading(g, starts_[i].heading_rad, x);
  *kappa = g.kappa_start_1_m + dk * u2 * u * (10.0 - 15.0 * u + 6.0 * u2);
  *dkappa = dk * 30.0 * u2 * (1.0 - 2.0 * u + u2) / g.length_m;
}

void Path::buildTable() {
  const int n = std::max(1, static_cast<int>(std::ceil(lap_length_m_ / kKnotStepM)));
  knot_step_m_ = lap_length_m_ / n;
  knot_p_.resize(static_cast<std::size_t>(n) + 1);
  knot_dp_.resize(knot_p_.size());
  knot_ddp_.resize(knot_p_.size());
  Eigen::Vector2d p = p_start_;
  for (int i = 0; i <= n; ++i) {
    const double s = i * knot_step_m_;
    if (i > 0) {
      // Integrate the tangent over [s - step, s], split at segment boundaries.
      const double s0 = s - knot_step_m_;
      for (std::size_t j = 0; j < segments_.size(); ++j) {
        const double a = std::max(s0, starts_[j].s_m);
        const double b = std::min(s, starts_[j].s_m + segments_[j].length_m);
        if (b > a) {
          p += integrateSegment(segments_[j], starts_[j].heading_rad, a - starts_[j].s_m,
                                b - starts_[j].s_m);
        }
      }
    }
    double heading = 0.0, kappa = 0.0, dkappa = 0.0;
    headingAt(std::min(s, lap_length_m_), &heading, &kappa, &dkappa);
    const Eigen::Vector2d tangent(std::cos(heading), std::sin(heading));
    knot_p_[static_cast<std::size_t>(i)] = p;
    knot_dp_[static_cast<std::size_t>(i)] = tangent;
    knot_ddp_[static_cast<std::size_t>(i)] = kappa * Eigen::Vector2d(-tangent.y(), tangent.x());
  }
}

PathPoint Path::at(double s_m) const {
  const double laps = std::floor(s_m / lap_length_m_);
  double s_lap = s_m - laps * lap_length_m_;
  s_lap = std::clamp(s_lap, 0.0, lap_length_m_);

  PathPoint out;
  double heading = 0.0;
  headingAt(s_lap, &heading, &out.curvature_1_m, &out.dcurvature_ds_1_m2);
  out.heading_rad = heading + laps * lap_turn_rad_;

  const std::size_t last = knot_p_.size() - 2;
  const std::size_t i = std::min(static_cast<std::size_t>(s_lap / knot_step_m_), last);
  const double h = knot_step_m_;
  const double u = (s_lap - static_cast<double>(i) * h) / h;
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  // Quintic Hermite basis (value, d/du, d2/du2) for p0, h p0', h^2 p0'', p1, h p1', h^2 p1''.
  const std::array<double, 6> b{
      1.0 - 10.0 * u3 + 15.0 * u4 - 6.0 * u5,    u - 6.0 * u3 + 8.0 * u4 - 3.0 * u5,
      0.5 * u2 - 1.5 * u3 + 1.5 * u4 - 0.5 * u5, 10.0 * u3 - 15.0 * u4 + 6.0 * u5,
      -4.0 * u3 + 7.0 * u4 - 3.0 * u5,           0.5 * u3 - u4 + 0.5 * u5};
  const std::array<double, 6> db{
      -30.0 * u2 + 60.0 * u3 - 30.0 * u4, 1.0 - 18.0 * u2 + 32.0 * u3 - 15.0 * u4,
      u - 4.5 * u2 + 6.0 * u3 - 2.5 * u4, 30.0 * u2 - 60.0 * u3 + 30.0 * u4,
      -12.0 * u2 + 28.0 * u3 - 15.0 * u4, 1.5 * u2 - 4.0 * u3 + 2.5 * u4};
  const std::array<double, 6> ddb{
      -60.0 * u + 180.0 * u2 - 120.0 * u3,   -36.0 * u + 96.0 * u2 - 60.0 * u3,
      1.0 - 9.0 * u + 18.0 * u2 - 10.0 * u3, 60.0 * u - 180.0 * u2 + 120.0 * u3,
      -24.0 * u + 84.0 * u2 - 60.0 * u3,     3.0 * u - 12.0 * u2 + 10.0 * u3};
  const std::array<Eigen::Vector2d, 6> c{knot_p_[i],           h * knot_dp_[i],
                                         h * h * knot_ddp_[i], knot_p_[i + 1],
                                         h * knot_dp_[i + 1],  h * h * knot_ddp_[i + 1]};
  for (std::size_t k = 0; k < 6; ++k) {
    out.p_world_m += b[k] * c[k];
    out.dp_ds += db[k] / h * c[k];
    out.d2p_ds2 += ddb[k] / (h * h) * c[k];
  }
  return out;
}

}  // namespace walkvio::sim
