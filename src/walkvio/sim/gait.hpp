#pragma once
// Trot schedule: diagonal pairs A = {LF, RH} and B = {RF, LH} swing half a stride apart.
// Stride k starts at c_k (c_0 = start of walking) and lasts T_k = T (1 + j n_k), with
// T = stance + swing, j the profile's timing_jitter and n_k ~ N(0,1) clamped to +-2; swing scales
// with the stride, sw_k = swing T_k / T. Within stride k:
//   pair A swings [c_k, c_k + sw_k],  pair B swings [c_k + T_k/2, c_k + T_k/2 + sw_k],
// so (swing < stance) both pairs stand together twice per stride and a pair always supports.
// Every event is rounded to the nanosecond once, here, so contact flags and foot positions agree.
//
// The gait phase phi(t) (2 pi per stride, phi(c_k) = 2 pi k) is a C2 quintic Hermite interpolant
// through the stride starts with slope 4 pi / (T_{k-1} + T_k) and zero curvature at each knot,
// extended linearly outside; the body wobble is driven by it.

#include <cstdint>
#include <limits>
#include <vector>

#include "walkvio/core/time.hpp"
#include "walkvio/sim/body_motion_jet.hpp"
#include "walkvio/sim/motion_profile.hpp"

namespace walkvio::sim {

/// One stance of one leg. The standing start has no touchdown and the last stance no liftoff:
/// those ends are +-infinity (seconds) and the int64 extremes (nanoseconds).
struct StanceInterval {
  TimeNs touchdown_ns = std::numeric_limits<TimeNs>::min();
  TimeNs liftoff_ns = std::numeric_limits<TimeNs>::max();
  double touchdown_s = -std::numeric_limits<double>::infinity();
  double liftoff_s = std::numeric_limits<double>::infinity();

  bool hasTouchdown() const { return touchdown_ns != std::numeric_limits<TimeNs>::min(); }
  bool hasLiftoff() const { return liftoff_ns != std::numeric_limits<TimeNs>::max(); }
  bool contains(TimeNs t_ns) const { return t_ns >= touchdown_ns && t_ns < liftoff_ns; }
};

class GaitSchedule {
 public:
  /// Strides from start_s until past end_s plus one stride. The jitter stream is derived from seed.
  GaitSchedule(const MotionProfile& profile, double start_s, double end_s, std::uint64_t seed);

  /// Stances of `leg` (LF RF LH RH), sorted; consecutive stances are separated by one swing.
  const std::vector<StanceInterval>& stances(int leg) const;
  /// Index into stances(leg) of the stance at or last before t (a swing follows it when t is
  /// past its liftoff).
  std::size_t stanceIndexAt(int leg, TimeNs t_ns) const;
  /// Touchdown times [s] of the diagonal pairs (one per pair touchdown), sorted.
  const std::vector<double>& pairTouchdownsS() const { return pair_touchdowns_s_; }

  /// Gait phase [rad] with its time derivatives.
  Jet phase(double t_s) const;
  /// Phase of a touchdown within the stride: 2 pi swing / stride [rad].
  double touchdownPhaseRad() const { return touchdown_phase_rad_; }

  struct StrideAt {
    int index;        ///< -1 before the first stride; numStrides() after the last
    double start_s;   ///< c_index (for index -1: c_0; past the end: the end knot)
    double period_s;  ///< T_index (nominal outside the strides)
  };
  StrideAt strideAt(double t_s) const;
  int numStrides() const { return static_cast<int>(stride_start_s_.size()) - 1; }

 private:
  std::vector<double> stride_start_s_;  // c_0 .. c_K (c_K ends the last stride)
  std::vector<double> knot_slope_;      // dphi/dt at each c_k [rad/s]
  std::vector<double> pair_touchdowns_s_;
  std::vector<std::vector<StanceInterval>> stances_;
  double nominal_stride_s_;
  double touchdown_phase_rad_;
};

}  // namespace walkvio::sim
