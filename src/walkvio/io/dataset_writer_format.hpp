#pragma once
// Locale-independent number text for the dataset writer: the shortest decimal that reads back to
// the same double (std::to_chars), and integers.

#include <charconv>
#include <cstdint>
#include <string>
#include <system_error>

namespace walkvio::io {

/// Appends the shortest round-trip text of v ("0.05", "9.81", "1.5e-05"); never locale-dependent.
inline void appendNumber(std::string& out, double v) {
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

inline void appendNumber(std::string& out, std::int64_t v) {
  char buf[24];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

inline void appendNumber(std::string& out, std::uint64_t v) {
  char buf[24];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

inline std::string numberText(double v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

inline std::string numberText(std::int64_t v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

inline std::string numberText(std::uint64_t v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

}  // namespace walkvio::io
