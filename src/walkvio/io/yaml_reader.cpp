#include "walkvio/io/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "walkvio/core/log.hpp"
#include "walkvio/io/dataset_writer_format.hpp"
#include "walkvio/io/opencv_yaml.hpp"

namespace walkvio::io {
namespace {

std::size_t markLine(const YAML::Mark& mark) {
  return mark.line >= 0 ? static_cast<std::size_t>(mark.line) + 1 : 0;
}

std::string lineSuffix(std::size_t line) {
  return line > 0 ? " (line " + std::to_string(line) + ")" : "";
}

}  // namespace

YamlNode YamlNode::parse(const std::string& text, const std::string& file) {
  try {
    return YamlNode(YAML::Load(text), file);
  } catch (const YAML::Exception& e) {
    throw ParseError(file, markLine(e.mark), e.msg);
  }
}

YamlNode YamlNode::loadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || !std::filesystem::is_regular_file(path)) throw ParseError(path, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ParseError(path, "read error");
  return parse(text.str(), path);
}

YamlNode YamlNode::loadOpenCvFile(const std::string& path) {
  return YamlNode(loadOpenCvYaml(path), path);
}

YamlNode::YamlNode(YAML::Node node, std::string file, std::string key)
    : node_(std::move(node)), file_(std::move(file)), key_(std::move(key)) {}

std::size_t YamlNode::line() const { return node_.IsDefined() ? markLine(node_.Mark()) : 0; }

void YamlNode::fail(const std::string& what) const {
  throw ConfigError(file_, key(), what + lineSuffix(line()));
}

void YamlNode::failKey(const std::string& name, const std::string& what) const {
  const YamlNode n = child(name);
  const std::size_t at = n.present() ? n.line() : line();
  throw ConfigError(file_, childKey(name), what + lineSuffix(at));
}

const YamlNode& YamlNode::requireMap() const {
  if (!isMap()) fail(present() ? "expected a map" : "missing key");
  return *this;
}

const YamlNode& YamlNode::requireSequence(const std::string& what) const {
  if (!isSequence()) fail(present() ? what : "missing key");
  return *this;
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::entries() const {
  requireMap();
  std::vector<std::pair<std::string, YamlNode>> out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      throw ConfigError(file_, key(),
                        "a key is not a plain name (line " +
                            std::to_string(markLine(kv.first.Mark())) + ")");
    }
    const std::string name = kv.first.Scalar();
    out.emplace_back(name, childAt(kv.second, childKey(name)));
  }
  return out;
}

void YamlNode::allowOnly(const std::vector<std::string>& allowed) const {
  for (const auto& [name, value] : entries()) {
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string valid;
    for (const std::string& k : allowed) valid += (valid.empty() ? "" : ", ") + k;
    // The line of the key itself: its value may be null (no mark of its own) or on a later line.
    std::size_t at = value.line();
    for (const auto& kv : node_) {
      if (kv.first.IsScalar() && kv.first.Scalar() == name) at = markLine(kv.first.Mark());
    }
    throw ConfigError(file_, childKey(name),
                      "unknown key" + lineSuffix(at) + "; expected one of: " + valid);
  }
}

bool YamlNode::has(const std::string& name) const {
  if (!isMap()) return false;
  const YAML::Node& map = node_;  // const access: never inserts the key
  return map[name].IsDefined();
}

YamlNode YamlNode::child(const std::string& name) const {
  if (!present() || isNull()) {
    return childAt(YAML::Node(YAML::NodeType::Undefined), childKey(name));
  }
  if (!isMap()) fail("expected a map");
  const YAML::Node& map = node_;  // const access: never inserts the key
  return childAt(map[name], childKey(name));
}

YamlNode YamlNode::required(const std::string& name) const {
  if (!isMap()) fail(present() ? "expected a map" : "missing key");
  const YamlNode n = child(name);
  if (!n.present()) throw ConfigError(file_, childKey(name), "missing key" + lineSuffix(line()));
  return n;
}

YamlNode YamlNode::element(std::size_t i) const {
  requireSequence();
  if (i >= size()) fail("expected at least " + std::to_string(i + 1) + " elements");
  const YAML::Node& seq = node_;
  return childAt(seq[i], key() + "[" + std::to_string(i) + "]");
}

std::vector<YamlNode> YamlNode::elements() const {
  requireSequence();
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back(element(i));
  return out;
}

void YamlNode::requireValue() const {
  if (!present()) fail("missing key");
  if (isNull()) fail("the value is unknown (null), but this key is required");
}

bool YamlNode::absentOrUnknown(const std::string& fallback_text) const {
  if (!present()) return true;
  if (!isNull()) return false;
  warnUnknown(fallback_text);
  return true;
}

void YamlNode::warnUnknown(const std::string& fallback) const {
  log::warn("{}:{}: key '{}' is null (unknown); using the default{}", file_, line(), key(),
            fallback.empty() ? "" : " " + fallback);
}

double YamlNode::scalarDouble() const {
  if (!isScalar()) fail("expected a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node_, value)) {
    fail("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(value)) fail("expected a finite number, got '" + node_.Scalar() + "'");
  return value;
}

bool YamlNode::scalarBool() const {
  bool value = false;
  if (!isScalar() || !YAML::convert<bool>::decode(node_, value)) {
    fail("expected true or false");
  }
  return value;
}

std::string YamlNode::scalarString() const {
  if (!isScalar()) fail("expected a string");
  return node_.Scalar();
}

std::string yamlDefaultText(double v) { return numberText(v); }
std::string yamlDefaultText(bool v) { return v ? "true" : "false"; }
std::string yamlDefaultText(const std::string& v) { return "'" + v + "'"; }

}  // namespace walkvio::io
