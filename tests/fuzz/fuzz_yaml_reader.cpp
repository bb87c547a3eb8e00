// libFuzzer target: io::YamlNode, the strict YAML reader under every config loader, on any
// document: every getter on every key of every map and element of every list fails only with
// ConfigError (ParseError for the syntax), and the numbers it returns are finite.
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/yaml_reader.hpp"

namespace {

using walkvio::io::YamlNode;

constexpr int kMaxDepth = 16;

/// Runs `read`, accepting a ConfigError (a value of the wrong type, unknown, out of place).
template <typename Read>
void tolerate(Read read) {
  try {
    read();
  } catch (const walkvio::ConfigError&) {
  }
}

void readAll(const YamlNode& map, const std::string& name) {
  using walkvio::fuzz::require;
  tolerate([&] { require(std::isfinite(map.get<double>(name)), "non-finite number"); });
  tolerate([&] { require(std::isfinite(map.get<double>(name, 1.5)), "non-finite default"); });
  tolerate([&] { map.get<int>(name); });
  tolerate([&] { map.get<std::int64_t>(name, 7); });
  tolerate([&] { map.get<std::uint64_t>(name); });
  tolerate([&] { map.get<bool>(name, false); });
  tolerate([&] { map.get<std::string>(name); });
  tolerate([&] { map.get<std::vector<double>>(name); });
  tolerate([&] { map.get<std::vector<std::string>>(name, {}); });
  tolerate([&] { (map.get<std::array<int, 2>>(name)); });
  tolerate([&] { require(map.get<Eigen::Vector3d>(name).allFinite(), "non-finite vector"); });
  tolerate([&] { map.get<Eigen::Matrix2d>(name, Eigen::Matrix2d::Zero()); });
  tolerate([&] { require(map.child(name).rowsColsData<4, 4>().allFinite(), "non-finite matrix"); });
  tolerate([&] {
    std::optional<double> value;
    map.read(name, value);
  });
}

void walk(const YamlNode& node, int depth) {
  if (depth > kMaxDepth) return;
  tolerate([&] { node.allowOnly({"a", "rows", "data"}); });
  if (node.isMap()) {
    std::vector<std::pair<std::string, YamlNode>> entries;
    tolerate([&] { entries = node.entries(); });
    for (const auto& [name, value] : entries) {
      readAll(node, name);
      walk(value, depth + 1);
    }
    readAll(node, "absent key");
  } else if (node.isSequence()) {
    for (const YamlNode& e : node.elements()) walk(e, depth + 1);
    tolerate([&] { node.element(node.size()); });
  } else {
    tolerate([&] { node.as<double>(); });
    tolerate([&] { node.child("x"); });
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  walkvio::fuzz::quietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    walk(YamlNode::parse(text, "fuzz.yaml"), 0);
  } catch (const walkvio::ParseError&) {
  }
  return 0;
}
