#pragma once
// Runs an embedded matplotlib script: `<python> - <args...>` with the script text on stdin. The
// interpreter is $WALKVIO_PYTHON, else /usr/bin/python3 (Debian's, with python3-matplotlib),
// else python3 on PATH. Used by `walkvio eval --plots` and `walkvio bench`.

#include <string>
#include <vector>

namespace walkvio::eval {

/// Throws walkvio::Error naming the command when the interpreter cannot start or fails.
void runPythonScript(const char* script, const std::vector<std::string>& args);

}  // namespace walkvio::eval
