#pragma once
// Error types thrown at io/config boundaries. Numerical failures inside the
// library are status returns, not exceptions.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace walkvio {

/// Base of every error walk-vio throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Malformed input data: names the file and, where known, the 1-based line.
class ParseError : public Error {
 public:
  ParseError(const std::string& file, std::size_t line, const std::string& what);
  ParseError(const std::string& file, const std::string& what);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }

 private:
  std::string file_;
  std::size_t line_ = 0;
};

/// A missing, unknown or ill-typed configuration key: names the file and the key.
class ConfigError : public Error {
 public:
  ConfigError(const std::string& file, const std::string& key, const std::string& what);

  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// Invalid arguments to a library function (empty input, inconsistent sizes, ...).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

}  // namespace walkvio
