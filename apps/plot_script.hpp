#pragma once
// Runs a figure script of tools/plots (matplotlib) for `walkvio eval --plots` and `walkvio bench`:
// `<python> <data dir>/tools/plots/<name> <args...>`, the data dir being dataDir() (command.hpp).
// The interpreter is $WALKVIO_PYTHON, else /usr/bin/python3 (Debian's, with python3-matplotlib),
// else python3 on PATH. A missing script, interpreter or matplotlib is not an error: the figures
// are left undrawn and the command that draws them by hand is reported instead.

#include <string>
#include <vector>

namespace walkvio::apps {

/// The shell command running the script with args (each argument quoted).
std::string plotCommand(const std::string& script_name, const std::vector<std::string>& args);

/// Runs the script. Returns an empty string when it ran and succeeded; else (script, interpreter
/// or matplotlib missing) why it did not run and the command to run by hand, after logging that
/// as a warning. Throws walkvio::Error naming the command when the script ran and failed.
std::string runPlotScript(const std::string& script_name, const std::vector<std::string>& args);

}  // namespace walkvio::apps
