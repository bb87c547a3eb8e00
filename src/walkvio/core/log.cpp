#include "walkvio/core/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <string>

#include "walkvio/core/errors.hpp"

namespace walkvio::log {

void logToStderr() {
  auto logger = spdlog::stderr_color_mt("walkvio");
  logger->set_pattern("%^[%l]%$ %v");
  spdlog::set_default_logger(std::move(logger));
}

void setLevel(Level level) {
  switch (level) {
    case Level::kDebug:
      spdlog::set_level(spdlog::level::debug);
      break;
    case Level::kInfo:
      spdlog::set_level(spdlog::level::info);
      break;
    case Level::kWarn:
      spdlog::set_level(spdlog::level::warn);
      break;
    case Level::kError:
      spdlog::set_level(spdlog::level::err);
      break;
    case Level::kOff:
      spdlog::set_level(spdlog::level::off);
      break;
  }
}

Level parseLevel(std::string_view name) {
  if (name == "debug") return Level::kDebug;
  if (name == "info") return Level::kInfo;
  if (name == "warn") return Level::kWarn;
  if (name == "error") return Level::kError;
  if (name == "off") return Level::kOff;
  throw InvalidArgument("unknown log level '" + std::string(name) +
                        "' (expected debug, info, warn, error or off)");
}

}  // namespace walkvio::log
