#include "walkvio/io/opencv_yaml.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "walkvio/core/errors.hpp"

namespace walkvio::io {
namespace {

bool wellFormedDirective(const std::string& line) {
  const std::size_t end = line.find_last_not_of(" \t\r");
  const std::string directive = end == std::string::npos ? "" : line.substr(0, end + 1);
  return directive.size() > 8 &&
         (directive.compare(0, 8, "%YAML:1.") == 0 || directive.compare(0, 8, "%YAML 1.") == 0) &&
         directive.find_first_not_of("0123456789", 8) == std::string::npos;
}

}  // namespace

YAML::Node loadOpenCvYaml(const std::string& path) {
  std::ifstream in(path);
  if (!in || !std::filesystem::is_regular_file(path)) throw ParseError(path, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw ParseError(path, "read error");
  std::string text = buffer.str();
  if (text.rfind("%YAML", 0) == 0) {
    const std::size_t end = text.find('\n');
    if (!wellFormedDirective(text.substr(0, end))) {
      throw ParseError(path, 1, "malformed YAML directive (expected \"%YAML:1.0\")");
    }
    text.erase(0, end == std::string::npos ? text.size() : end);
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParseError(path, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
  if (!root.IsMap()) throw ParseError(path, "expected a YAML map at the top level");
  return root;
}

}  // namespace walkvio::io
