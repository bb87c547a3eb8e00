#pragma once
// Keeping the rows of a time-stamped table (IMU, joint states, contacts, foot forces) in strictly
// increasing stamp order while reading them.
//
// A row whose stamp is not after the last kept row is normally skipped. When its stamp lies after a
// kept row at most kMaxJumpRows back, the kept rows after that one may instead be a lone jump ahead
// (a glitch such as one stamp +1000 s): skipping would then throw away every row that follows the
// glitch. The next row's stamp decides: if it continues after the last kept row, the new row is the
// odd one and is skipped; otherwise the kept rows that jumped ahead are dropped. Every dropped row is
// warned about with its file and line.

#include <charconv>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "walkvio/core/log.hpp"
#include "walkvio/core/time.hpp"

namespace walkvio::io {

/// Kept rows that may be dropped again when the stamps after them go back below theirs.
constexpr std::size_t kMaxJumpRows = 3;

/// The integer stamp of the first field of `fields`, if it is one (for the look-ahead below).
inline std::optional<TimeNs> peekStamp(const std::vector<std::string>& fields) {
  if (fields.empty()) return std::nullopt;
  TimeNs t_ns = 0;
  const std::string& f = fields.front();
  const auto result = std::from_chars(f.data(), f.data() + f.size(), t_ns);
  if (result.ec != std::errc() || result.ptr != f.data() + f.size()) return std::nullopt;
  return t_ns;
}

/// Appends `sample` (read from `line` of `file`) to `rows` under the rule above; `lines` holds the
/// line of every kept row; `next_t_ns` is the stamp of the row after this one, if known. Returns
/// the number of rows dropped (the new one or earlier ones).
template <typename Sample>
std::size_t appendInStampOrder(std::vector<Sample>& rows, std::vector<std::size_t>& lines,
                               const Sample& sample, std::size_t line, const std::string& file,
                               std::optional<TimeNs> next_t_ns) {
  std::size_t later = 0;  // kept rows stamped after the new one, counted up to kMaxJumpRows + 1
  while (later < rows.size() && later <= kMaxJumpRows &&
         rows[rows.size() - 1 - later].t_ns > sample.t_ns) {
    ++later;
  }
  const bool after_earlier = later == rows.size() || rows[rows.size() - 1 - later].t_ns < sample.t_ns;
  const bool next_continues = next_t_ns.has_value() && !rows.empty() && *next_t_ns > rows.back().t_ns;
  if (later > kMaxJumpRows || !after_earlier || (later > 0 && next_continues)) {
    log::warn("{}:{}: stamp not after the previous row, row skipped", file, line);
    return 1;
  }
  for (std::size_t i = 0; i < later; ++i) {
    log::warn("{}:{}: stamp {} s ahead of the rows that follow it, row dropped", file, lines.back(),
              nsToSeconds(rows.back().t_ns) - nsToSeconds(sample.t_ns));  // no int64 overflow
    rows.pop_back();
    lines.pop_back();
  }
  rows.push_back(sample);
  lines.push_back(line);
  return later;
}

}  // namespace walkvio::io
