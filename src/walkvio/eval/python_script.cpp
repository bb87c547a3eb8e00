#include "walkvio/eval/python_script.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "walkvio/core/errors.hpp"

namespace walkvio::eval {

namespace {

std::string pythonInterpreter() {
  if (const char* env = std::getenv("WALKVIO_PYTHON")) return env;
  if (std::filesystem::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void runPythonScript(const char* script, const std::vector<std::string>& args) {
  std::string command = shellQuote(pythonInterpreter()) + " -";
  for (const std::string& a : args) command += " " + shellQuote(a);
  command += " > /dev/null";
  std::FILE* pipe = popen(command.c_str(), "w");
  if (pipe == nullptr) throw Error("cannot start the plotting interpreter: " + command);
  std::fputs(script, pipe);
  const int status = pclose(pipe);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw Error("plotting failed (" + command +
                "); is python3-matplotlib installed? Run scripts/install-deps.sh");
  }
}

}  // namespace walkvio::eval
