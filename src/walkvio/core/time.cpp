#include "walkvio/core/time.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace walkvio {

TimeNs secondsToNs(double t_s) { return static_cast<TimeNs>(std::llround(t_s * 1e9)); }

namespace {

std::optional<TimeNs> parseViaDouble(std::string_view text) {
  const std::string copy(text);
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || !std::isfinite(value)) return std::nullopt;
  const double ns = value * 1e9;
  if (std::fabs(ns) >= 9.2e18) return std::nullopt;
  return static_cast<TimeNs>(std::llround(ns));
}

}  // namespace

std::optional<TimeNs> parseSecondsToNs(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text.find_first_of("eE") != std::string_view::npos) return parseViaDouble(text);

  std::size_t pos = 0;
  bool negative = false;
  if (text[pos] == '+' || text[pos] == '-') {
    negative = text[pos] == '-';
    ++pos;
  }
  // Accumulate whole seconds and the fraction in nanoseconds, guarding against overflow.
  constexpr TimeNs kMaxSeconds = std::numeric_limits<TimeNs>::max() / kNsPerSecond - 1;
  TimeNs seconds = 0;
  std::size_t n_int_digits = 0;
  for (; pos < text.size() && text[pos] >= '0' && text[pos] <= '9'; ++pos, ++n_int_digits) {
    seconds = seconds * 10 + (text[pos] - '0');
    if (seconds > kMaxSeconds) return std::nullopt;
  }
  TimeNs fraction_ns = 0;
  std::size_t n_frac_digits = 0;
  bool round_up = false;
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    for (; pos < text.size() && text[pos] >= '0' && text[pos] <= '9'; ++pos, ++n_frac_digits) {
      if (n_frac_digits < 9) {
        fraction_ns = fraction_ns * 10 + (text[pos] - '0');
      } else if (n_frac_digits == 9) {
        round_up = text[pos] >= '5';
      }
    }
  }
  if (pos != text.size() || n_int_digits + n_frac_digits == 0) return std::nullopt;
  for (std::size_t i = n_frac_digits; i < 9; ++i) fraction_ns *= 10;
  TimeNs total = seconds * kNsPerSecond + fraction_ns + (round_up ? 1 : 0);
  return negative ? -total : total;
}

std::string formatNsAsSeconds(TimeNs t_ns) {
  const bool negative = t_ns < 0;
  // Work in unsigned to handle INT64_MIN safely.
  const std::uint64_t magnitude =
      negative ? static_cast<std::uint64_t>(-(t_ns + 1)) + 1U : static_cast<std::uint64_t>(t_ns);
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%s%llu.%09llu", negative ? "-" : "",
                static_cast<unsigned long long>(magnitude / 1000000000ULL),
                static_cast<unsigned long long>(magnitude % 1000000000ULL));
  return buffer;
}

}  // namespace walkvio
