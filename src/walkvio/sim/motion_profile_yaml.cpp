#include "walkvio/sim/motion_profile_yaml.hpp"

#include <array>
#include <string>
#include <vector>

#include "walkvio/core/math.hpp"
#include "walkvio/io/dataset_writer_format.hpp"
#include "walkvio/io/yaml_reader.hpp"

namespace walkvio::sim {

using io::numberText;
using io::YamlNode;

namespace {

constexpr double kDegToRad = kPi / 180.0;

/// One map of the profile: every key required; unknown keys are reported first (a misspelt key
/// reads better as "unknown" than as the correct key "missing").
YamlNode section(const YamlNode& parent, const std::string& name,
                 const std::vector<std::string>& keys) {
  const YamlNode node = parent.required(name);
  node.requireValue();
  node.requireMap();
  node.allowOnly(keys);
  return node;
}

/// map[key] as a finite number >= lower (> lower when `strict`).
double number(const YamlNode& map, const char* key, double lower, bool strict) {
  const double v = map.get<double>(key);
  if (strict ? !(v > lower) : !(v >= lower)) {
    map.child(key).fail(std::string("must be ") + (strict ? "> " : ">= ") + numberText(lower));
  }
  return v;
}

/// Four signs, each 1 or -1.
std::array<int, 4> signs4(const YamlNode& map, const char* key) {
  const YamlNode n = map.required(key);
  n.requireValue();
  if (n.isSequence() && n.size() == 4) {
    std::array<int, 4> out{};
    bool ok = true;
    for (std::size_t i = 0; i < 4 && ok; ++i) {
      const YamlNode e = n.element(i);
      ok = e.isScalar() && YAML::convert<int>::decode(e.yaml(), out[i]) &&
           (out[i] == 1 || out[i] == -1);
    }
    if (ok) return out;
  }
  n.fail("expected a list of 4 signs (1 or -1)");
}

sim::MotionProfile fromNode(const YamlNode& root) {
  sim::MotionProfile p;
  root.requireMap();
  root.allowOnly({"name", "gait", "stance", "wobble", "shock", "mass_kg"});
  p.name = root.get<std::string>("name");
  {
    const YamlNode m = section(root, "gait", {"stance_s", "swing_s", "swing_height_m", "timing_jitter"});
    p.stance_s = number(m, "stance_s", 0.0, true);
    p.swing_s = number(m, "swing_s", 0.0, true);
    if (!(p.swing_s < p.stance_s)) m.child("swing_s").fail("must be shorter than gait.stance_s");
    p.swing_height_m = number(m, "swing_height_m", 0.0, false);
    p.timing_jitter = number(m, "timing_jitter", 0.0, false);
    if (!(p.timing_jitter < 0.1)) m.child("timing_jitter").fail("must be < 0.1");
  }
  {
    const YamlNode m = section(root, "stance", {"base_height_m", "foot_forward_offset_m",
                                                "foot_lateral_offset_m", "knee_angle_signs",
                                                "load_ramp_s"});
    p.base_height_m = number(m, "base_height_m", 0.0, true);
    p.foot_forward_offset_m = m.get<double>("foot_forward_offset_m");
    p.foot_lateral_offset_m = m.get<double>("foot_lateral_offset_m");
    p.knee_angle_signs = signs4(m, "knee_angle_signs");
    p.load_ramp_s = number(m, "load_ramp_s", 0.0, true);
  }
  {
    const YamlNode m = section(root, "wobble", {"roll_amplitude_deg", "pitch_amplitude_deg",
                                                "yaw_amplitude_deg", "heave_amplitude_m",
                                                "sway_amplitude_m", "surge_amplitude_m",
                                                "amplitude_jitter"});
    p.roll_amplitude_rad = kDegToRad * number(m, "roll_amplitude_deg", 0.0, false);
    p.pitch_amplitude_rad = kDegToRad * number(m, "pitch_amplitude_deg", 0.0, false);
    p.yaw_amplitude_rad = kDegToRad * number(m, "yaw_amplitude_deg", 0.0, false);
    p.heave_amplitude_m = number(m, "heave_amplitude_m", 0.0, false);
    p.sway_amplitude_m = number(m, "sway_amplitude_m", 0.0, false);
    p.surge_amplitude_m = number(m, "surge_amplitude_m", 0.0, false);
    p.amplitude_jitter = number(m, "amplitude_jitter", 0.0, false);
    if (!(p.amplitude_jitter < 0.5)) m.child("amplitude_jitter").fail("must be < 0.5");
  }
  {
    const YamlNode m = section(root, "shock", {"accel_m_s2", "angular_rate_deg_s", "frequency_hz",
                                               "decay_s", "jitter"});
    p.shock_accel_m_s2 = number(m, "accel_m_s2", 0.0, false);
    p.shock_angular_rate_rad_s = kDegToRad * number(m, "angular_rate_deg_s", 0.0, false);
    p.shock_frequency_hz = number(m, "frequency_hz", 0.0, true);
    p.shock_decay_s = number(m, "decay_s", 0.0, true);
    p.shock_jitter = number(m, "jitter", 0.0, false);
    if (!(p.shock_jitter < 0.5)) m.child("jitter").fail("must be < 0.5");
  }
  p.mass_kg = number(root, "mass_kg", 0.0, true);
  return p;
}

}  // namespace

sim::MotionProfile parseMotionProfile(const std::string& yaml_text, const std::string& name) {
  return fromNode(YamlNode::parse(yaml_text, name));
}

sim::MotionProfile loadMotionProfile(const std::string& path) {
  return fromNode(YamlNode::loadFile(path));
}

}  // namespace walkvio::sim
