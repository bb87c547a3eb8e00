#pragma once
// Time inside walk-vio is int64 nanoseconds. Seconds appear only at
// file boundaries (TUM trajectories), converted here.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace walkvio {

/// Nanoseconds since an arbitrary epoch (EuRoC: Unix epoch).
using TimeNs = std::int64_t;

constexpr TimeNs kNsPerSecond = 1'000'000'000;

/// t_s = t_ns * 1e-9. Exact for |t| < 2^53 ns (~104 days); beyond, rounded to nearest double.
inline double nsToSeconds(TimeNs t_ns) { return static_cast<double>(t_ns) * 1e-9; }

/// Rounds to the nearest nanosecond. Prefer parseSecondsToNs for text: a double cannot hold a
/// Unix time to the nanosecond.
TimeNs secondsToNs(double t_s);

/// Parses a decimal number of seconds ("1403638158.1950969696", "-0.5", "1.4e9") to
/// nanoseconds. Plain decimals are converted exactly (digits beyond the 9th are rounded half
/// away from zero); exponent notation goes through double. Returns nullopt for anything that is
/// not a finite number or that overflows int64 nanoseconds.
std::optional<TimeNs> parseSecondsToNs(std::string_view text);

/// Formats nanoseconds as seconds with 9 decimals, exactly ("1403638158.195096970").
std::string formatNsAsSeconds(TimeNs t_ns);

}  // namespace walkvio
