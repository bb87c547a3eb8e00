// io::YamlNode, the strict YAML reader under every config loader: typed values, unknown keys,
// finite numbers, null / ~ as "unknown" (default + warning when optional, error when required)
// and errors naming the file, the key path and the line.

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>

#include "support/fixtures.hpp"
#include "support/log_capture.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/yaml_reader.hpp"

namespace walkvio::io {
namespace {

using walkvio::testing::LogCapture;

/// Runs `read`, which must throw a ConfigError for `key`; returns its message.
std::string configError(const std::function<void()>& read, const std::string& key) {
  try {
    read();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for " << key;
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const char* const kText =
    "rate_hz: 200.5\n"          // 1
    "count: 7\n"                // 2
    "big: 12345678901234\n"     // 3
    "enabled: true\n"           // 4
    "name: cam0\n"              // 5
    "list: [1, 2.5, -3]\n"      // 6
    "names: [a, b]\n"           // 7
    "p: [1, 2, 3]\n"            // 8
    "m: [1, 2, 3, 4]\n"         // 9
    "T:\n"                      // 10
    "  rows: 2\n"               // 11
    "  cols: 2\n"               // 12
    "  data: [1, 2, 3, 4]\n"    // 13
    "group:\n"                  // 14
    "  inner: 3\n"              // 15
    "  deep: {value: .nan}\n"   // 16
    "unknown_a: ~\n"            // 17
    "unknown_b: null\n"         // 18
    "unknown_c:\n"              // 19
    "bad_int: 1.5\n"            // 20
    "inf: .inf\n"               // 21
    "text_number: abc\n";       // 22

TEST(YamlReader, TypedValues) {
  const YamlNode root = YamlNode::parse(kText, "test.yaml");
  EXPECT_EQ(root.file(), "test.yaml");
  EXPECT_EQ(root.key(), "<root>");
  EXPECT_DOUBLE_EQ(root.get<double>("rate_hz"), 200.5);
  EXPECT_EQ(root.get<int>("count"), 7);
  EXPECT_DOUBLE_EQ(root.get<double>("count"), 7.0);
  EXPECT_EQ(root.get<std::int64_t>("big"), 12345678901234);
  EXPECT_TRUE(root.get<bool>("enabled"));
  EXPECT_EQ(root.get<std::string>("name"), "cam0");
  EXPECT_EQ(root.get<std::vector<double>>("list"), (std::vector<double>{1.0, 2.5, -3.0}));
  EXPECT_EQ(root.get<std::vector<std::string>>("names"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ((root.get<std::array<int, 3>>("p")), (std::array<int, 3>{1, 2, 3}));
  EXPECT_EQ(root.get<Eigen::Vector3d>("p"), Eigen::Vector3d(1, 2, 3));
  Eigen::Matrix2d m;
  m << 1, 2, 3, 4;  // row major in the file
  EXPECT_EQ(root.get<Eigen::Matrix2d>("m"), m);
  EXPECT_EQ((root.child("T").rowsColsData<2, 2>()), m);
  const YamlNode group = root.child("group");
  EXPECT_EQ(group.key(), "group");
  EXPECT_EQ(group.line(), 15u);
  EXPECT_EQ(group.get<int>("inner"), 3);
  EXPECT_EQ(group.child("deep").key(), "group.deep");
}

TEST(YamlReader, OptionalValuesKeepTheirDefaultWhenAbsent) {
  const YamlNode root = YamlNode::parse(kText, "test.yaml");
  EXPECT_DOUBLE_EQ(root.get<double>("absent", 4.5), 4.5);
  EXPECT_DOUBLE_EQ(root.get<double>("rate_hz", 4.5), 200.5);
  int value = 3;
  EXPECT_FALSE(root.read("absent", value));
  EXPECT_EQ(value, 3);
  EXPECT_TRUE(root.read("count", value));
  EXPECT_EQ(value, 7);
  // An absent group reads as an empty map: every optional value keeps its default.
  const YamlNode none = root.child("no_group");
  EXPECT_FALSE(none.present());
  EXPECT_EQ(none.get<int>("x", 11), 11);
  EXPECT_FALSE(none.has("x"));
}

TEST(YamlReader, NullOptionalValueIsUnknownDefaultAndWarning) {
  const YamlNode root = YamlNode::parse(kText, "test.yaml");
  for (const char* key : {"unknown_a", "unknown_b", "unknown_c"}) {
    LogCapture log;
    EXPECT_DOUBLE_EQ(root.get<double>(key, 2.5), 2.5) << key;
    const std::string warning = log.text();
    EXPECT_TRUE(contains(warning, "test.yaml")) << warning;
    EXPECT_TRUE(contains(warning, std::string("'") + key + "'")) << warning;
    EXPECT_TRUE(contains(warning, "unknown")) << warning;
    EXPECT_TRUE(contains(warning, "2.5")) << warning;
  }
  LogCapture log;
  Eigen::Vector3d v(1, 2, 3);
  EXPECT_FALSE(root.read("unknown_a", v));
  EXPECT_EQ(v, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(contains(log.text(), "test.yaml:17: key 'unknown_a'")) << log.text();
}

TEST(YamlReader, NullRequiredValueIsAnError) {
  const YamlNode root = YamlNode::parse(kText, "test.yaml");
  const std::string what = configError([&] { root.get<double>("unknown_a"); }, "unknown_a");
  EXPECT_TRUE(contains(what, "test.yaml")) << what;
  EXPECT_TRUE(contains(what, "unknown")) << what;
  EXPECT_TRUE(contains(what, "line 17")) << what;
  // A null list element is never optional.
  const YamlNode list = YamlNode::parse("v: [1, ~, 3]\n", "list.yaml");
  const std::string element =
      configError([&] { list.get<std::vector<double>>("v", {}); }, "v[1]");
  EXPECT_TRUE(contains(element, "unknown")) << element;
}

TEST(YamlReader, WrongTypesNameFileKeyAndLine) {
  const YamlNode root = YamlNode::parse(kText, "test.yaml");
  std::string what = configError([&] { root.get<int>("bad_int"); }, "bad_int");
  EXPECT_TRUE(contains(what, "test.yaml")) << what;
  EXPECT_TRUE(contains(what, "line 20")) << what;
  EXPECT_TRUE(contains(what, "integer")) << what;
  what = configError([&] { root.get<double>("text_number"); }, "text_number");
  EXPECT_TRUE(contains(what, "'abc'")) << what;
  EXPECT_TRUE(contains(what, "line 22")) << what;
  configError([&] { root.get<bool>("name"); }, "name");
  configError([&] { root.get<std::string>("group"); }, "group");
  configError([&] { root.get<double>("list"); }, "list");
  configError([&] { root.get<Eigen::Vector3d>("m"); }, "m");
  configError([&] { (root.get<std::array<double, 2>>("p")); }, "p");
  configError([&] { root.get<std::vector<int>>("list"); }, "list[1]");
  configError([&] { root.child("name").child("x"); }, "name");
  what = configError([&] { root.get<double>("missing"); }, "missing");
  EXPECT_TRUE(contains(what, "missing key")) << what;
  what = configError([&] { root.child("group").get<double>("missing"); }, "group.missing");
  EXPECT_TRUE(contains(what, "line 15")) << what;  // the map that lacks the key
  configError([&] { root.child("m").rowsColsData<2, 2>(); }, "m");
  configError([&] { root.child("T").rowsColsData<3, 3>(); }, "T");
}

TEST(YamlReader, NonFiniteNumbersAreRejected) {
  const YamlNode root = YamlNode::parse(kText, "test.yaml");
  std::string what = configError([&] { root.get<double>("inf"); }, "inf");
  EXPECT_TRUE(contains(what, "finite")) << what;
  EXPECT_TRUE(contains(what, "line 21")) << what;
  what = configError([&] { root.child("group").child("deep").get<double>("value", 1.0); },
                     "group.deep.value");
  EXPECT_TRUE(contains(what, "line 16")) << what;
  const YamlNode list = YamlNode::parse("v: [1, -.inf, 3]\n", "list.yaml");
  configError([&] { list.get<Eigen::Vector3d>("v"); }, "v[1]");
}

TEST(YamlReader, UnknownKeys) {
  const YamlNode root = YamlNode::parse("a: 1\nb:\n  x: 1\n  typo: 2\n", "keys.yaml");
  root.allowOnly({"a", "b"});
  const std::string what =
      configError([&] { root.child("b").allowOnly({"x", "y"}); }, "b.typo");
  EXPECT_TRUE(contains(what, "keys.yaml")) << what;
  EXPECT_TRUE(contains(what, "unknown key (line 4)")) << what;
  EXPECT_TRUE(contains(what, "x, y")) << what;
  configError([&] { root.allowOnly({"a"}); }, "b");
  // A key that is not a plain name names the map holding it.
  const YamlNode odd = YamlNode::parse("m:\n  [a, b]: 1\n", "odd.yaml");
  const std::string plain = configError([&] { odd.child("m").allowOnly({"a"}); }, "m");
  EXPECT_TRUE(contains(plain, "not a plain name")) << plain;
  configError([&] { YamlNode::parse("[a]: 1\n", "odd.yaml").entries(); }, "<root>");
}

TEST(YamlReader, EntriesAndElements) {
  const YamlNode root = YamlNode::parse("m: {b: 2, a: 1}\ns: [x, y]\n", "e.yaml");
  const auto entries = root.child("m").entries();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].first, "b");  // file order
  EXPECT_EQ(entries[0].second.key(), "m.b");
  EXPECT_EQ(entries[1].second.as<int>(), 1);
  const auto elements = root.child("s").elements();
  ASSERT_EQ(elements.size(), 2u);
  EXPECT_EQ(elements[1].key(), "s[1]");
  EXPECT_EQ(elements[1].as<std::string>(), "y");
  EXPECT_TRUE(root.has("m"));
  EXPECT_FALSE(root.has("n"));
}

TEST(YamlReader, SyntaxAndFileErrorsAreParseErrorsWithTheLine) {
  try {
    YamlNode::parse("a: 1\nb: [1, 2\n", "broken.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "broken.yaml");
    EXPECT_GT(e.line(), 1u);
  }
  EXPECT_THROW(YamlNode::loadFile("/nonexistent/walkvio.yaml"), ParseError);
  const auto dir = testing::makeTempDir("yaml_reader");
  const std::string path = (dir / "c.yaml").string();
  std::ofstream(path) << "x: 2\n";
  EXPECT_EQ(YamlNode::loadFile(path).get<int>("x"), 2);
  std::ofstream(path) << "%YAML:1.0\n---\nx: 3\ny: [1, 2]\n";
  const YamlNode cv = YamlNode::loadOpenCvFile(path);
  EXPECT_EQ(cv.get<int>("x"), 3);
  EXPECT_EQ(cv.child("y").line(), 4u);  // lines match the file after the directive
}

}  // namespace
}  // namespace walkvio::io
