#pragma once
// Greedy one-to-one timestamp association (TUM / rpg tool): every pair (a, b) of an estimate stamp
// and a ground-truth stamp with |t_a - (t_b + offset)| < max_dt is a candidate; candidates are
// taken closest first (ties: lower estimate index, then lower ground-truth index) while neither
// side is used yet.

#include <cstddef>
#include <utility>
#include <vector>

#include "walkvio/core/time.hpp"

namespace walkvio::eval {

struct AssociationOptions {
  TimeNs max_dt_ns = 20'000'000;  ///< strict bound on |dt| (rpg: 0.02 s)
  TimeNs offset_ns = 0;           ///< added to the ground-truth stamps before matching
};

/// Index pairs (estimate, ground truth), sorted by estimate index. Both inputs must be sorted
/// non-decreasing (the trajectory readers guarantee it); throws InvalidArgument otherwise. Repeated
/// estimate stamps (a relocalized SLAM estimate) compete like any other: the first of them wins a
/// tie, a later one takes the closest ground-truth stamp still free within max_dt, or none.
std::vector<std::pair<std::size_t, std::size_t>> associate(const std::vector<TimeNs>& est_t_ns,
                                                           const std::vector<TimeNs>& gt_t_ns,
                                                           const AssociationOptions& options = {});

}  // namespace walkvio::eval
