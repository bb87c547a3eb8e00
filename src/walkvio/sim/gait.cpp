#include "walkvio/sim/gait.hpp"

#include <algorithm>
#include <cmath>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/types.hpp"
#include "walkvio/sim/rng.hpp"

namespace walkvio::sim {

namespace {

constexpr double kTwoPi = 6.283185307179586476925;
constexpr int kLF = 0, kRF = 1, kLH = 2, kRH = 3;

TimeNs roundToNs(double t_s) { return static_cast<TimeNs>(std::llround(t_s * 1e9)); }

StanceInterval makeStance(TimeNs td_ns, TimeNs lo_ns) {
  StanceInterval s;
  s.touchdown_ns = td_ns;
  s.liftoff_ns = lo_ns;
  if (s.hasTouchdown()) s.touchdown_s = nsToSeconds(td_ns);
  if (s.hasLiftoff()) s.liftoff_s = nsToSeconds(lo_ns);
  return s;
}

}  // namespace

GaitSchedule::GaitSchedule(const MotionProfile& profile, double start_s, double end_s,
                           std::uint64_t seed)
    : stances_(kNumLegs),
      nominal_stride_s_(profile.strideS()),
      touchdown_phase_rad_(kTwoPi * profile.swing_s / profile.strideS()) {
  validateMotionProfile(profile);
  if (!(end_s >= start_s)) throw InvalidArgument("gait: end before start");
  Rng rng(deriveSeed(seed, "gait_timing"));
  const double T = nominal_stride_s_;

  // Stride starts (rounded to ns) and the swing events of both pairs.
  std::vector<TimeNs> c_ns{roundToNs(start_s)};
  std::vector<TimeNs> lo_a, td_a, lo_b, td_b;
  while (nsToSeconds(c_ns.back()) <= end_s + T) {
    const double n = std::clamp(rng.normal(), -2.0, 2.0);
    const double Tk = T * (1.0 + profile.timing_jitter * n);
    const double sw = profile.swing_s * Tk / T;
    const double c = nsToSeconds(c_ns.back());
    lo_a.push_back(c_ns.back());
    td_a.push_back(roundToNs(c + sw));
    lo_b.push_back(roundToNs(c + 0.5 * Tk));
    td_b.push_back(roundToNs(c + 0.5 * Tk + sw));
    c_ns.push_back(roundToNs(c + Tk));
  }
  for (const TimeNs c : c_ns) stride_start_s_.push_back(nsToSeconds(c));

  const std::size_t K = lo_a.size();
  for (std::size_t k = 0; k <= K; ++k) {
    const double prev = k == 0 ? stride_start_s_[1] - stride_start_s_[0]
                               : stride_start_s_[k] - stride_start_s_[k - 1];
    const double next = k == K ? prev : stride_start_s_[k + 1] - stride_start_s_[k];
    knot_slope_.push_back(2.0 * kTwoPi / (prev + next));
  }

  const auto fill = [&](const std::vector<TimeNs>& lo, const std::vector<TimeNs>& td, int leg) {
    auto& out = stances_[static_cast<std::size_t>(leg)];
    out.push_back(makeStance(std::numeric_limits<TimeNs>::min(), lo.front()));
    for (std::size_t k = 0; k < K; ++k) {
      out.push_back(makeStance(td[k], k + 1 < K ? lo[k + 1] : std::numeric_limits<TimeNs>::max()));
    }
  };
  fill(lo_a, td_a, kLF);
  fill(lo_a, td_a, kRH);
  fill(lo_b, td_b, kRF);
  fill(lo_b, td_b, kLH);

  for (std::size_t k = 0; k < K; ++k) {
    pair_touchdowns_s_.push_back(nsToSeconds(td_a[k]));
    pair_touchdowns_s_.push_back(nsToSeconds(td_b[k]));
  }
  std::sort(pair_touchdowns_s_.begin(), pair_touchdowns_s_.end());
}

const std::vector<StanceInterval>& GaitSchedule::stances(int leg) const {
  if (leg < 0 || leg >= kNumLegs) throw InvalidArgument("gait: bad leg index");
  return stances_[static_cast<std::size_t>(leg)];
}

std::size_t GaitSchedule::stanceIndexAt(int leg, TimeNs t_ns) const {
  const auto& s = stances(leg);
  const auto it = std::upper_bound(s.begin(), s.end(), t_ns, [](TimeNs t, const StanceInterval& x) {
    return t < x.touchdown_ns;
  });
  return it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
}

GaitSchedule::StrideAt GaitSchedule::strideAt(double t_s) const {
  const auto& c = stride_start_s_;
  if (t_s < c.front()) return {-1, c.front(), nominal_stride_s_};
  const int K = numStrides();
  if (t_s >= c.back()) return {K, c.back(), nominal_stride_s_};
  const auto it = std::upper_bound(c.begin(), c.end(), t_s);
  const int k = static_cast<int>(it - c.begin()) - 1;
  const auto i = static_cast<std::size_t>(k);
  return {k, c[i], c[i + 1] - c[i]};
}

Jet GaitSchedule::phase(double t_s) const {
  const StrideAt at = strideAt(t_s);
  const int K = numStrides();
  if (at.index < 0) {
    return {knot_slope_.front() * (t_s - at.start_s), knot_slope_.front(), 0.0};
  }
  if (at.index >= K) {
    return {kTwoPi * K + knot_slope_.back() * (t_s - at.start_s), knot_slope_.back(), 0.0};
  }
  const auto k = static_cast<std::size_t>(at.index);
  const double h = at.period_s;
  const double u = (t_s - at.start_s) / h;
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  const double p0 = kTwoPi * at.index, p1 = p0 + kTwoPi;
  const double m0 = h * knot_slope_[k], m1 = h * knot_slope_[k + 1];
  // Quintic Hermite with zero second derivatives at both knots.
  const double v = (1.0 - 10.0 * u3 + 15.0 * u4 - 6.0 * u5) * p0 +
                   (u - 6.0 * u3 + 8.0 * u4 - 3.0 * u5) * m0 +
                   (10.0 * u3 - 15.0 * u4 + 6.0 * u5) * p1 + (-4.0 * u3 + 7.0 * u4 - 3.0 * u5) * m1;
  const double dv = (-30.0 * u2 + 60.0 * u3 - 30.0 * u4) * (p0 - p1) +
                    (1.0 - 18.0 * u2 + 32.0 * u3 - 15.0 * u4) * m0 +
                    (-12.0 * u2 + 28.0 * u3 - 15.0 * u4) * m1;
  const double ddv = (-60.0 * u + 180.0 * u2 - 120.0 * u3) * (p0 - p1) +
                     (-36.0 * u + 96.0 * u2 - 60.0 * u3) * m0 +
                     (-24.0 * u + 84.0 * u2 - 60.0 * u3) * m1;
  return {v, dv / h, ddv / (h * h)};
}

}  // namespace walkvio::sim
