#include "plot_script.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "command.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"

namespace walkvio::apps {
namespace {
namespace fs = std::filesystem;

std::string pythonInterpreter() {
  if (const char* env = std::getenv("WALKVIO_PYTHON")) return env;
  if (fs::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

fs::path scriptPath(const std::string& script_name) {
  return dataDir() / "tools" / "plots" / script_name;
}

/// std::system's status: true when the command exited with status 0.
bool succeeded(int status) { return status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0; }

}  // namespace

std::string plotCommand(const std::string& script_name, const std::vector<std::string>& args) {
  std::string command =
      shellQuote(pythonInterpreter()) + " " + shellQuote(scriptPath(script_name).string());
  for (const std::string& a : args) command += " " + shellQuote(a);
  return command;
}

std::string runPlotScript(const std::string& script_name, const std::vector<std::string>& args) {
  const std::string command = plotCommand(script_name, args);
  std::string missing;
  if (!fs::is_regular_file(scriptPath(script_name))) {
    missing = scriptPath(script_name).string() + " not found (set WALKVIO_DATA_DIR to the folder " +
              "holding tools/plots/)";
  } else if (!succeeded(std::system(
                 (shellQuote(pythonInterpreter()) + " -c 'import matplotlib' > /dev/null 2>&1")
                     .c_str()))) {
    missing = pythonInterpreter() + " with matplotlib not available (scripts/install-deps.sh)";
  }
  if (!missing.empty()) {
    const std::string reason = missing + "; to draw the figures run: " + command;
    log::warn("figures not drawn: {}", reason);
    return reason;
  }
  if (!succeeded(std::system((command + " > /dev/null").c_str()))) {
    throw Error("plotting failed: " + command);
  }
  return {};
}

}  // namespace walkvio::apps
