#include "walkvio/core/errors.hpp"

namespace walkvio {

ParseError::ParseError(const std::string& file, std::size_t line, const std::string& what)
    : Error(file + ":" + std::to_string(line) + ": " + what), file_(file), line_(line) {}

ParseError::ParseError(const std::string& file, const std::string& what)
    : Error(file + ": " + what), file_(file) {}

ConfigError::ConfigError(const std::string& file, const std::string& key, const std::string& what)
    : Error(file + ": key '" + key + "': " + what), key_(key) {}

}  // namespace walkvio
