// The motion profile loader: the shipped profiles load with their documented numbers; unknown,
// missing, ill-typed and out-of-range keys are rejected naming the file and the key.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "support/fixtures.hpp"
#include "sim/test_motion_support.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/core/math.hpp"

namespace walkvio::sim {
namespace {

constexpr double kDeg = kPi / 180.0;

TEST(MotionProfileYaml, LoadsTheShippedProfiles) {
  const MotionProfile small = testing::profile("small");
  EXPECT_EQ(small.name, "small");
  EXPECT_DOUBLE_EQ(small.stance_s, 0.30);
  EXPECT_DOUBLE_EQ(small.swing_s, 0.25);
  EXPECT_DOUBLE_EQ(small.swing_height_m, 0.06);
  EXPECT_DOUBLE_EQ(small.timing_jitter, 0.0);
  EXPECT_DOUBLE_EQ(small.roll_amplitude_rad, 0.3 * kDeg);
  EXPECT_EQ(small.knee_angle_signs, (std::array<int, 4>{-1, -1, 1, 1}));
  EXPECT_NO_THROW(validateMotionProfile(small));

  const MotionProfile large = testing::profile("large");
  EXPECT_EQ(large.name, "large");
  EXPECT_DOUBLE_EQ(large.strideS(), 0.70);
  EXPECT_DOUBLE_EQ(large.swing_height_m, 0.10);
  EXPECT_DOUBLE_EQ(large.mass_kg, 50.0);
  EXPECT_NO_THROW(validateMotionProfile(large));
}

std::string shippedText() {
  std::ifstream in(testing::sourcePath("config/sim/motion_large.yaml"));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Writes `text` to a temporary file, loads it and returns the ConfigError's key and message.
std::pair<std::string, std::string> configErrorOf(const std::string& text) {
  const std::string path =
      walkvio::testing::writeTempFile("motion_profile_yaml", "bad_motion.yaml", text).string();
  try {
    sim::loadMotionProfile(path);
  } catch (const ConfigError& e) {
    return {e.key(), e.what()};
  }
  return {"<no ConfigError>", ""};
}

std::string replaced(const std::string& text, const std::string& pattern, const std::string& with) {
  const std::string out = std::regex_replace(text, std::regex(pattern), with);
  EXPECT_NE(out, text) << pattern;
  return out;
}

TEST(MotionProfileYaml, RejectsBadKeysNamingFileAndKey) {
  const std::string good = shippedText();
  const struct {
    std::string pattern, with, key;
  } cases[] = {
      {"  stance_s: 0.38", "  stance_sec: 0.38", "gait.stance_sec"},                // misspelt
      {"  roll_amplitude_deg: 2.5\n", "", "wobble.roll_amplitude_deg"},             // missing
      {"  swing_height_m: 0.10", "  swing_height_m: high", "gait.swing_height_m"},  // ill-typed
      {"  swing_s: 0.32", "  swing_s: 0.40", "gait.swing_s"},      // swing >= stance
      {"  decay_s: 0.025", "  decay_s: -0.025", "shock.decay_s"},  // out of range
      {"knee_angle_signs: \\[-1, -1, 1, 1\\]", "knee_angle_signs: [-1, 1, 1]",
       "stance.knee_angle_signs"},                            // wrong size
      {"mass_kg: 50.0", "mass_kg: [50]", "mass_kg"},          // not a scalar
      {"mass_kg: 50.0", "mass_kg: 50.0\nextra: 1", "extra"},  // unknown at root
      {"name: large", "name: {a: 1}", "name"},
  };
  for (const auto& c : cases) {
    const auto [key, what] = configErrorOf(replaced(good, c.pattern, c.with));
    EXPECT_EQ(key, c.key) << c.pattern;
    EXPECT_NE(what.find("bad_motion.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find(c.key), std::string::npos) << what;
  }
}

TEST(MotionProfileYaml, RejectsUnreadableFilesAndSyntax) {
  EXPECT_THROW(sim::loadMotionProfile("/nonexistent/motion.yaml"), ParseError);
  try {
    sim::parseMotionProfile("name: x\ngait: [1, 2\n", "broken.yaml");
    FAIL() << "no ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "broken.yaml");
    EXPECT_GE(e.line(), 2u);
  }
}

}  // namespace
}  // namespace walkvio::sim
