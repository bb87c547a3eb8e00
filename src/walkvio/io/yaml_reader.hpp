#pragma once
// The one strict YAML reader under every walk-vio config loader (rules: docs/config-files.md).
//
// A YamlNode is a view of one yaml-cpp node that knows its file and its dotted key path
// ("imu.vibration.rate_hz", "legs.LF.joints[2]"). Every error is a walkvio::ConfigError naming the
// file, the key path and the 1-based line of the node (yaml-cpp's Mark):
//   <file>: key '<key path>': <what> (line <n>)
// The top-level map's key path is "<root>".
//
// Values:
//   - numbers must be finite (.nan, .inf are rejected); integers are YAML integers;
//   - `null` / `~` (and an empty value) is "unknown": for an optional value the default is used
//     and a warning naming the file, the line and the key is logged; for a required value it is
//     an error "the value is unknown";
//   - maps reject keys outside their list of allowed keys (allowOnly), and keys that are not
//     plain names.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "walkvio/core/errors.hpp"

namespace walkvio::io {

class YamlNode {
 public:
  /// A plain YAML file. Throws ParseError ("cannot open the file"; syntax errors with the line).
  static YamlNode loadFile(const std::string& path);
  /// YAML text; `file` names it in errors. Throws ParseError for syntax errors.
  static YamlNode parse(const std::string& text, const std::string& file);
  /// A file in OpenCV's FileStorage dialect (io::loadOpenCvYaml: "%YAML:1.0", top level a map).
  static YamlNode loadOpenCvFile(const std::string& path);

  /// A view of `node` read from `file` at key path `key` ("" for the top level).
  YamlNode(YAML::Node node, std::string file, std::string key = "");

  const std::string& file() const { return file_; }
  /// The dotted key path; "<root>" for the top level.
  std::string key() const { return key_.empty() ? "<root>" : key_; }
  /// 1-based line of the node; 0 when unknown (an absent key).
  std::size_t line() const;
  /// The underlying yaml-cpp node (read only).
  const YAML::Node& yaml() const { return node_; }

  /// False for an absent key (child() of a key the map does not have).
  bool present() const { return node_.IsDefined(); }
  /// `null`, `~` or an empty value: "unknown".
  bool isNull() const { return node_.IsDefined() && node_.IsNull(); }
  bool isMap() const { return present() && node_.IsMap(); }
  bool isSequence() const { return present() && node_.IsSequence(); }
  bool isScalar() const { return present() && node_.IsScalar(); }
  /// Number of elements (sequence) or entries (map); 0 otherwise.
  std::size_t size() const { return present() ? node_.size() : 0; }

  /// Throws ConfigError(file, key path, what + " (line n)").
  [[noreturn]] void fail(const std::string& what) const;
  /// Throws for map key `name` (its line when present, else this map's line).
  [[noreturn]] void failKey(const std::string& name, const std::string& what) const;

  // ---- structure --------------------------------------------------------------------------

  /// Throws for an absent node ("missing key") or a null one ("the value is unknown").
  void requireValue() const;
  /// Throws unless this is a map ("expected a map").
  const YamlNode& requireMap() const;
  /// Throws unless this is a sequence (`what` defaults to "expected a list").
  const YamlNode& requireSequence(const std::string& what = "expected a list") const;
  /// Throws for the first key of this map outside `allowed` ("unknown key ...; expected one of:
  /// ...") or one that is not a plain name. Throws unless this is a map.
  void allowOnly(const std::vector<std::string>& allowed) const;
  /// True when this map has `name` (also when its value is null). False for a non-map.
  bool has(const std::string& name) const;
  /// The value of `name`; absent (present() false) when this node is absent or null or has no
  /// such key; throws when this node is neither absent, null nor a map.
  YamlNode child(const std::string& name) const;
  /// The value of `name`; throws "missing key" when absent (a null value is returned as is).
  YamlNode required(const std::string& name) const;
  /// Element i of a sequence (key path "key[i]").
  YamlNode element(std::size_t i) const;
  /// The elements of a sequence (throws unless this is a sequence).
  std::vector<YamlNode> elements() const;
  /// The entries of a map in file order, the key checked to be a plain name.
  std::vector<std::pair<std::string, YamlNode>> entries() const;

  // ---- values -----------------------------------------------------------------------------
  // T: bool, any integer type, double, float, std::string, std::vector<T>, std::array<T, N>,
  // fixed-size Eigen::Matrix<double, R, C> (a flat list of R*C numbers, row major).

  /// This node's value; throws when it is absent ("missing key"), null ("the value is
  /// unknown") or of the wrong type.
  template <typename T>
  T as() const;

  /// map[name], required.
  template <typename T>
  T get(const std::string& name) const {
    return required(name).as<T>();
  }
  /// map[name], optional: `fallback` when absent, and when null (with a warning).
  template <typename T>
  T get(const std::string& name, const T& fallback) const {
    T value = fallback;
    read(name, value);
    return value;
  }
  /// map[name] into `value` when present and not null; `value` (the default) stays otherwise,
  /// with a warning when null. Returns true when a value was read.
  template <typename T>
  bool read(const std::string& name, T& value) const;
  /// As read(name, T&) for a value whose default is "not given" (stays empty when absent/null).
  template <typename T>
  bool read(const std::string& name, std::optional<T>& value) const;
  /// For an optional value read by hand: true when this node is absent, and when it is null
  /// (then with the "unknown: default used" warning, `fallback_text` naming the default).
  bool absentOrUnknown(const std::string& fallback_text = "") const;

  /// A {rows: R, cols: C, data: [R*C numbers, row major]} map (EuRoC T_BS, OpenCV's
  /// !!opencv-matrix). Other keys are not checked here (callers use allowOnly).
  template <int R, int C>
  Eigen::Matrix<double, R, C> rowsColsData() const;

 private:
  YamlNode childAt(const YAML::Node& node, const std::string& key) const {
    return YamlNode(node, file_, key);
  }
  std::string childKey(const std::string& name) const {
    return key_.empty() ? name : key_ + "." + name;
  }
  /// Logs the warning for a null optional value; `fallback` is the default's text (may be "").
  void warnUnknown(const std::string& fallback) const;

  double scalarDouble() const;
  bool scalarBool() const;
  std::string scalarString() const;
  template <typename T>
  T scalarInteger() const;

  template <typename T>
  struct Tag {};
  template <typename T>
  T decode(Tag<T>) const;
  template <typename T>
  std::vector<T> decode(Tag<std::vector<T>>) const;
  template <typename T, std::size_t N>
  std::array<T, N> decode(Tag<std::array<T, N>>) const;
  template <int R, int C, int O, int MR, int MC>
  Eigen::Matrix<double, R, C, O, MR, MC> decode(Tag<Eigen::Matrix<double, R, C, O, MR, MC>>) const;

  YAML::Node node_;
  std::string file_;
  std::string key_;
};

/// The text of a default value for the null warning ("" for lists and matrices).
std::string yamlDefaultText(double v);
std::string yamlDefaultText(bool v);
std::string yamlDefaultText(const std::string& v);
template <typename T>
std::string yamlDefaultText(const T& v) {
  if constexpr (std::is_integral_v<T>) {
    return std::to_string(v);
  } else if constexpr (std::is_floating_point_v<T>) {
    return yamlDefaultText(static_cast<double>(v));
  } else {
    return "";
  }
}

// ---- implementation -----------------------------------------------------------------------

template <typename T>
T YamlNode::scalarInteger() const {
  if (!isScalar()) fail("expected an integer");
  T value{};
  if (!YAML::convert<T>::decode(node_, value)) {
    fail("expected an integer, got '" + node_.Scalar() + "'");
  }
  return value;
}

template <typename T>
T YamlNode::decode(Tag<T>) const {
  if constexpr (std::is_same_v<T, bool>) {
    return scalarBool();
  } else if constexpr (std::is_integral_v<T>) {
    return scalarInteger<T>();
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(scalarDouble());
  } else if constexpr (std::is_same_v<T, std::string>) {
    return scalarString();
  } else {
    static_assert(sizeof(T) == 0, "YamlNode: unsupported value type");
  }
}

template <typename T>
std::vector<T> YamlNode::decode(Tag<std::vector<T>>) const {
  requireSequence();
  std::vector<T> out;
  out.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) out.push_back(element(i).as<T>());
  return out;
}

template <typename T, std::size_t N>
std::array<T, N> YamlNode::decode(Tag<std::array<T, N>>) const {
  if (!isSequence() || size() != N) {
    fail("expected a list of " + std::to_string(N) + " values");
  }
  std::array<T, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = element(i).as<T>();
  return out;
}

template <int R, int C, int O, int MR, int MC>
Eigen::Matrix<double, R, C, O, MR, MC> YamlNode::decode(
    Tag<Eigen::Matrix<double, R, C, O, MR, MC>>) const {
  static_assert(R > 0 && C > 0, "YamlNode: only fixed-size Eigen matrices");
  constexpr std::size_t n = static_cast<std::size_t>(R) * static_cast<std::size_t>(C);
  if (!isSequence() || size() != n) {
    fail("expected a list of " + std::to_string(n) + " numbers");
  }
  Eigen::Matrix<double, R, C, O, MR, MC> m;
  for (std::size_t i = 0; i < n; ++i) {
    m(static_cast<Eigen::Index>(i) / C, static_cast<Eigen::Index>(i) % C) =
        element(i).as<double>();
  }
  return m;
}

template <typename T>
T YamlNode::as() const {
  requireValue();
  return decode(Tag<T>{});
}

template <typename T>
bool YamlNode::read(const std::string& name, T& value) const {
  const YamlNode n = child(name);
  if (n.absentOrUnknown(yamlDefaultText(value))) return false;
  value = n.as<T>();
  return true;
}

template <typename T>
bool YamlNode::read(const std::string& name, std::optional<T>& value) const {
  const YamlNode n = child(name);
  if (n.absentOrUnknown(value ? yamlDefaultText(*value) : "(none)")) return false;
  value = n.as<T>();
  return true;
}

template <int R, int C>
Eigen::Matrix<double, R, C> YamlNode::rowsColsData() const {
  requireMap();
  if (get<double>("rows") != R || get<double>("cols") != C) {
    fail("expected rows: " + std::to_string(R) + " and cols: " + std::to_string(C));
  }
  const YamlNode data = required("data");
  return data.as<Eigen::Matrix<double, R, C>>();
}

}  // namespace walkvio::io
