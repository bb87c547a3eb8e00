#include "walkvio/sim/motion_profile_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include "walkvio/core/errors.hpp"
#include "walkvio/io/yaml_key.hpp"

namespace walkvio::sim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// One YAML map with a fixed set of keys, all required. Unknown keys are reported first (a
/// misspelt key reads better as "unknown" than as the correct key "missing").
class RequiredMap {
 public:
  RequiredMap(const YAML::Node& node, std::string file, std::string prefix,
              std::initializer_list<const char*> keys)
      : node_(node),
        file_(std::move(file)),
        prefix_(std::move(prefix)),
        keys_(keys.begin(), keys.end()) {
    if (!node_.IsMap())
      throw ConfigError(file_, prefix_.empty() ? "<root>" : prefix_, "expected a map");
    for (const auto& kv : node_) {
      const std::string key = io::yamlKeyName(kv.first, file_, prefix_);
      if (keys_.count(key) == 0) {
        std::string valid;
        for (const auto& k : keys) valid += std::string(valid.empty() ? "" : ", ") + k;
        throw ConfigError(file_, full(key.c_str()),
                          "unknown key" + lineText(kv.first) + "; expected one of: " + valid);
      }
    }
  }

  double number(const char* key) {
    const YAML::Node n = require(key);
    try {
      const double v = n.as<double>();
      if (std::isfinite(v)) return v;
    } catch (const YAML::Exception&) {
    }
    throw ConfigError(file_, full(key), "expected a finite number" + lineText(n));
  }
  /// A number >= lower (strictly greater when `strict`).
  double number(const char* key, double lower, bool strict) {
    const double v = number(key);
    if (strict ? !(v > lower) : !(v >= lower)) {
      throw ConfigError(file_, full(key),
                        std::string("must be ") + (strict ? "> " : ">= ") + std::to_string(lower) +
                            lineText(require(key)));
    }
    return v;
  }
  std::string text(const char* key) {
    const YAML::Node n = require(key);
    if (!n.IsScalar()) throw ConfigError(file_, full(key), "expected text" + lineText(n));
    return n.as<std::string>();
  }
  std::array<int, 4> signs4(const char* key) {
    const YAML::Node n = require(key);
    std::array<int, 4> out{};
    if (n.IsSequence() && n.size() == 4) {
      bool ok = true;
      for (std::size_t i = 0; i < 4 && ok; ++i) {
        try {
          out[i] = n[i].as<int>();
          ok = out[i] == 1 || out[i] == -1;
        } catch (const YAML::Exception&) {
          ok = false;
        }
      }
      if (ok) return out;
    }
    throw ConfigError(file_, full(key), "expected a list of 4 signs (1 or -1)" + lineText(n));
  }
  RequiredMap child(const char* key, std::initializer_list<const char*> keys) {
    return RequiredMap(require(key), file_, full(key), keys);
  }
  void fail(const char* key, const std::string& what) const {
    throw ConfigError(file_, full(key), what);
  }

 private:
  YAML::Node require(const char* key) {
    const YAML::Node n = node_[key];
    if (!n || n.IsNull()) throw ConfigError(file_, full(key), "missing key");
    return n;
  }
  std::string full(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  static std::string lineText(const YAML::Node& n) {
    return " (line " + std::to_string(n.Mark().line + 1) + ")";
  }

  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> keys_;
};

sim::MotionProfile fromNode(const YAML::Node& root, const std::string& file) {
  sim::MotionProfile p;
  RequiredMap r(root, file, "", {"name", "gait", "stance", "wobble", "shock", "mass_kg"});
  p.name = r.text("name");
  {
    RequiredMap m = r.child("gait", {"stance_s", "swing_s", "swing_height_m", "timing_jitter"});
    p.stance_s = m.number("stance_s", 0.0, true);
    p.swing_s = m.number("swing_s", 0.0, true);
    if (!(p.swing_s < p.stance_s)) m.fail("swing_s", "must be shorter than gait.stance_s");
    p.swing_height_m = m.number("swing_height_m", 0.0, false);
    p.timing_jitter = m.number("timing_jitter", 0.0, false);
    if (!(p.timing_jitter < 0.1)) m.fail("timing_jitter", "must be < 0.1");
  }
  {
    RequiredMap m = r.child("stance", {"base_height_m", "foot_forward_offset_m",
                                       "foot_lateral_offset_m", "knee_angle_signs", "load_ramp_s"});
    p.base_height_m = m.number("base_height_m", 0.0, true);
    p.foot_forward_offset_m = m.number("foot_forward_offset_m");
    p.foot_lateral_offset_m = m.number("foot_lateral_offset_m");
    p.knee_angle_signs = m.signs4("knee_angle_signs");
    p.load_ramp_s = m.number("load_ramp_s", 0.0, true);
  }
  {
    RequiredMap m = r.child("wobble", {"roll_amplitude_deg", "pitch_amplitude_deg",
                                       "yaw_amplitude_deg", "heave_amplitude_m", "sway_amplitude_m",
                                       "surge_amplitude_m", "amplitude_jitter"});
    p.roll_amplitude_rad = kDegToRad * m.number("roll_amplitude_deg", 0.0, false);
    p.pitch_amplitude_rad = kDegToRad * m.number("pitch_amplitude_deg", 0.0, false);
    p.yaw_amplitude_rad = kDegToRad * m.number("yaw_amplitude_deg", 0.0, false);
    p.heave_amplitude_m = m.number("heave_amplitude_m", 0.0, false);
    p.sway_amplitude_m = m.number("sway_amplitude_m", 0.0, false);
    p.surge_amplitude_m = m.number("surge_amplitude_m", 0.0, false);
    p.amplitude_jitter = m.number("amplitude_jitter", 0.0, false);
    if (!(p.amplitude_jitter < 0.5)) m.fail("amplitude_jitter", "must be < 0.5");
  }
  {
    RequiredMap m =
        r.child("shock", {"accel_m_s2", "angular_rate_deg_s", "frequency_hz", "decay_s", "jitter"});
    p.shock_accel_m_s2 = m.number("accel_m_s2", 0.0, false);
    p.shock_angular_rate_rad_s = kDegToRad * m.number("angular_rate_deg_s", 0.0, false);
    p.shock_frequency_hz = m.number("frequency_hz", 0.0, true);
    p.shock_decay_s = m.number("decay_s", 0.0, true);
    p.shock_jitter = m.number("jitter", 0.0, false);
    if (!(p.shock_jitter < 0.5)) m.fail("jitter", "must be < 0.5");
  }
  p.mass_kg = r.number("mass_kg", 0.0, true);
  return p;
}

}  // namespace

sim::MotionProfile parseMotionProfile(const std::string& yaml_text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ParseError(name, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
  return fromNode(root, name);
}

sim::MotionProfile loadMotionProfile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, "cannot open the motion profile");
  std::ostringstream text;
  text << in.rdbuf();
  return parseMotionProfile(text.str(), path);
}

}  // namespace walkvio::sim
