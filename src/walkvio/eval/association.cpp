#include "walkvio/eval/association.hpp"

#include <algorithm>
#include <tuple>

#include "walkvio/core/errors.hpp"

namespace walkvio::eval {

std::vector<std::pair<std::size_t, std::size_t>> associate(const std::vector<TimeNs>& est_t_ns,
                                                           const std::vector<TimeNs>& gt_t_ns,
                                                           const AssociationOptions& options) {
  if (!std::is_sorted(est_t_ns.begin(), est_t_ns.end()) ||
      !std::is_sorted(gt_t_ns.begin(), gt_t_ns.end())) {
    throw InvalidArgument("associate: timestamps must be sorted");
  }
  if (options.max_dt_ns <= 0) throw InvalidArgument("associate: max_dt_ns must be positive");

  // Candidates: for each estimate, the ground-truth stamps within the window (binary search).
  struct Candidate {
    TimeNs dt;
    std::size_t est;
    std::size_t gt;
  };
  std::vector<Candidate> candidates;
  for (std::size_t a = 0; a < est_t_ns.size(); ++a) {
    const TimeNs target = est_t_ns[a] - options.offset_ns;  // gt stamp b with |a - (b+off)| small
    auto it = std::upper_bound(gt_t_ns.begin(), gt_t_ns.end(), target - options.max_dt_ns);
    for (; it != gt_t_ns.end() && *it < target + options.max_dt_ns; ++it) {
      const TimeNs dt = est_t_ns[a] - (*it + options.offset_ns);
      candidates.push_back({dt < 0 ? -dt : dt, a, static_cast<std::size_t>(it - gt_t_ns.begin())});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& l, const Candidate& r) {
    return std::tie(l.dt, l.est, l.gt) < std::tie(r.dt, r.est, r.gt);
  });

  std::vector<bool> est_used(est_t_ns.size(), false);
  std::vector<bool> gt_used(gt_t_ns.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> matches;
  for (const Candidate& c : candidates) {
    if (est_used[c.est] || gt_used[c.gt]) continue;
    est_used[c.est] = true;
    gt_used[c.gt] = true;
    matches.emplace_back(c.est, c.gt);
  }
  std::sort(matches.begin(), matches.end());
  return matches;
}

}  // namespace walkvio::eval
