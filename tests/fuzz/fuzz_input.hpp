#pragma once
// Support for the libFuzzer targets of tests/fuzz. Most walk-vio readers take a path, so a target
// writes the fuzzer's bytes to a file in a scratch folder of this process (under /dev/shm when it
// exists) and calls the reader on it. A reader may only fail with walkvio::ParseError or
// walkvio::ConfigError: any other exception escapes the target and libFuzzer reports it as a crash.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace walkvio::fuzz {

/// The scratch folder of this process (created on first use, removed at exit).
const std::filesystem::path& scratchDir();

/// Writes `size` bytes to scratchDir() / relative (parent folders created); returns the path.
std::string writeInput(const std::filesystem::path& relative, const std::uint8_t* data,
                       std::size_t size);

/// The same for text the target makes itself.
std::string writeText(const std::filesystem::path& relative, const std::string& text);

/// Turns off walk-vio's logging (the readers warn for every skipped row).
void quietLogs();

/// Aborts with `what` on stderr when `condition` is false: a property of what a reader returned.
void require(bool condition, const char* what);

}  // namespace walkvio::fuzz

/// Runs `statement`, accepting only walk-vio's input errors.
#define WALKVIO_FUZZ_EXPECT_INPUT_ERRORS(statement) \
  try {                                             \
    statement;                                      \
  } catch (const walkvio::ParseError&) {            \
  } catch (const walkvio::ConfigError&) {           \
  }
