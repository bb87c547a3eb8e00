#include "fuzz_input.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include "walkvio/core/log.hpp"

namespace walkvio::fuzz {
namespace {

namespace fs = std::filesystem;

/// Owns the scratch folder; the destructor (at exit) removes it.
class ScratchDir {
 public:
  ScratchDir() {
    const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    path_ = base / ("walkvio-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

const fs::path& scratchDir() {
  static const ScratchDir dir;
  return dir.path();
}

std::string writeInput(const fs::path& relative, const std::uint8_t* data, std::size_t size) {
  const fs::path path = scratchDir() / relative;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path.string();
}

std::string writeText(const fs::path& relative, const std::string& text) {
  return writeInput(relative, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

void quietLogs() { log::setLevel(log::Level::kOff); }

void require(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz: property violated: %s\n", what);
  std::abort();
}

}  // namespace walkvio::fuzz
