#pragma once
// The one logging facade of walk-vio. Library code logs through these functions only; the
// backend (spdlog) stays an implementation detail that apps configure via setLogLevel.

#include <spdlog/spdlog.h>

#include <string_view>
#include <utility>

namespace walkvio::log {

enum class Level { kDebug, kInfo, kWarn, kError, kOff };

/// For command-line programs: log to stderr (stdout stays for results) as "[level] message".
void logToStderr();

/// Sets the minimum level that is printed (default: info).
void setLevel(Level level);

/// Parses "debug", "info", "warn", "error", "off"; throws walkvio::InvalidArgument otherwise.
Level parseLevel(std::string_view name);

template <typename... Args>
void debug(spdlog::format_string_t<Args...> fmt, Args&&... args) {
  spdlog::debug(fmt, std::forward<Args>(args)...);
}
template <typename... Args>
void info(spdlog::format_string_t<Args...> fmt, Args&&... args) {
  spdlog::info(fmt, std::forward<Args>(args)...);
}
template <typename... Args>
void warn(spdlog::format_string_t<Args...> fmt, Args&&... args) {
  spdlog::warn(fmt, std::forward<Args>(args)...);
}
template <typename... Args>
void error(spdlog::format_string_t<Args...> fmt, Args&&... args) {
  spdlog::error(fmt, std::forward<Args>(args)...);
}

}  // namespace walkvio::log
