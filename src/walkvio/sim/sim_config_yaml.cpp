#include "walkvio/sim/sim_config_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "walkvio/core/errors.hpp"
#include "walkvio/io/dataset_writer_format.hpp"
#include "walkvio/io/yaml_key.hpp"

namespace walkvio::sim {
namespace {

/// Reads the keys of one YAML map into struct fields; remembers which keys were read so that
/// unknown keys can be reported with their full dotted name.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string file, std::string prefix)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
      throw ConfigError(file_, prefix_.empty() ? "<root>" : prefix_, "expected a map");
    }
  }

  template <typename T>
  void get(const char* key, T& out) {
    const std::optional<YAML::Node> n = lookup(key);
    if (!n) return;
    try {
      out = n->as<T>();
    } catch (const YAML::Exception&) {
      throw ConfigError(file_, full(key),
                        "wrong type (line " + std::to_string(n->Mark().line + 1) + ")");
    }
  }

  void getVector3(const char* key, Eigen::Vector3d& out) {
    const std::optional<YAML::Node> found = lookup(key);
    if (!found) return;
    const YAML::Node& n = *found;
    if (!n.IsSequence() || n.size() != 3) {
      throw ConfigError(file_, full(key), "expected a list of 3 numbers");
    }
    for (std::size_t i = 0; i < 3; ++i) {
      try {
        out[static_cast<Eigen::Index>(i)] = n[i].as<double>();
      } catch (const YAML::Exception&) {
        throw ConfigError(file_, full(key), "expected a list of 3 numbers");
      }
    }
  }

  MapReader child(const char* key) {
    const std::optional<YAML::Node> n = lookup(key);
    return MapReader(n ? *n : YAML::Node(), file_, full(key));
  }

  /// Throws for the first key that no get/child call asked for.
  void finish() const {
    if (!node_.IsDefined() || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      const std::string key = io::yamlKeyName(kv.first, file_, prefix_);
      if (read_.count(key) == 0) throw ConfigError(file_, full(key.c_str()), "unknown key");
    }
  }

 private:
  /// The value of `key`, or nullopt when this map or the key is absent.
  std::optional<YAML::Node> lookup(const char* key) {
    read_.insert(key);
    if (!node_.IsDefined() || !node_.IsMap()) return std::nullopt;
    const YAML::Node& map = node_;  // const access: no key is created
    const YAML::Node n = map[key];
    if (!n.IsDefined()) return std::nullopt;
    return n;
  }
  std::string full(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> read_;
};

sim::SensorConfig fromNode(const YAML::Node& root, const std::string& file,
                           const sim::SensorConfig& base) {
  sim::SensorConfig c = base;
  MapReader r(root, file, "");
  {
    MapReader m = r.child("camera");
    sim::CameraRigConfig& k = c.camera;
    m.get("enabled", k.enabled);
    m.get("width_px", k.width_px);
    m.get("height_px", k.height_px);
    m.get("fx_px", k.fx_px);
    m.get("fy_px", k.fy_px);
    m.get("cx_px", k.cx_px);
    m.get("cy_px", k.cy_px);
    m.get("rate_hz", k.rate_hz);
    m.get("baseline_m", k.baseline_m);
    m.getVector3("p_base_cam0_m", k.p_base_cam0_m);
    m.get("pitch_down_deg", k.pitch_down_deg);
    m.get("yaw_left_deg", k.yaw_left_deg);
    m.get("roll_deg", k.roll_deg);
    m.get("exposure_s", k.exposure_s);
    m.get("blur_samples", k.blur_samples);
    m.get("pixel_noise_std", k.pixel_noise_std);
    m.finish();
  }
  {
    MapReader m = r.child("imu");
    sim::ImuConfig& k = c.imu;
    m.get("rate_hz", k.rate_hz);
    m.get("min_internal_rate_hz", k.min_internal_rate_hz);
    m.get("lowpass_cutoff_hz", k.lowpass_cutoff_hz);
    m.get("lowpass_half_width_s", k.lowpass_half_width_s);
    m.get("gyro_noise_density", k.gyro_noise_density);
    m.get("accel_noise_density", k.accel_noise_density);
    m.get("gyro_random_walk", k.gyro_random_walk);
    m.get("accel_random_walk", k.accel_random_walk);
    m.getVector3("gyro_bias_initial_rad_s", k.gyro_bias_initial_rad_s);
    m.getVector3("accel_bias_initial_m_s2", k.accel_bias_initial_m_s2);
    m.get("gravity_m_s2", k.gravity_m_s2);
    MapReader v = m.child("vibration");
    v.get("amplitude_m_s2", k.vibration.amplitude_m_s2);
    v.get("frequency_hz", k.vibration.frequency_hz);
    v.get("decay_time_s", k.vibration.decay_time_s);
    v.get("amplitude_jitter", k.vibration.amplitude_jitter);
    v.get("lateral_ratio", k.vibration.lateral_ratio);
    v.finish();
    m.finish();
  }
  {
    MapReader m = r.child("encoders");
    m.get("rate_hz", c.encoders.rate_hz);
    m.get("position_noise_rad", c.encoders.position_noise_rad);
    m.get("velocity_noise_rad_s", c.encoders.velocity_noise_rad_s);
    m.get("foot_force_noise_N", c.encoders.foot_force_noise_N);
    m.finish();
  }
  {
    MapReader m = r.child("ground_truth");
    m.get("rate_hz", c.ground_truth.rate_hz);
    m.finish();
  }
  r.get("start_time_ns", c.start_time_ns);
  r.finish();
  return c;
}

void line(std::ostringstream& os, int indent, const char* key, double v) {
  os << std::string(static_cast<std::size_t>(indent), ' ') << key << ": " << io::numberText(v) << '\n';
}
void line(std::ostringstream& os, int indent, const char* key, int v) {
  os << std::string(static_cast<std::size_t>(indent), ' ') << key << ": "
     << io::numberText(static_cast<std::int64_t>(v)) << '\n';
}
void line(std::ostringstream& os, int indent, const char* key, bool v) {
  os << std::string(static_cast<std::size_t>(indent), ' ') << key << ": " << (v ? "true" : "false")
     << '\n';
}
void line(std::ostringstream& os, int indent, const char* key, const Eigen::Vector3d& v) {
  os << std::string(static_cast<std::size_t>(indent), ' ') << key << ": [" << io::numberText(v.x())
     << ", " << io::numberText(v.y()) << ", " << io::numberText(v.z()) << "]\n";
}

}  // namespace

sim::SensorConfig parseSensorConfig(const std::string& yaml_text, const std::string& name,
                                    const sim::SensorConfig& base) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ParseError(name, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
  return fromNode(root, name, base);
}

sim::SensorConfig loadSensorConfig(const std::string& yaml_path, const sim::SensorConfig& base) {
  std::ifstream in(yaml_path);
  if (!in) throw ParseError(yaml_path, "cannot open the sensor config");
  std::ostringstream text;
  text << in.rdbuf();
  return parseSensorConfig(text.str(), yaml_path, base);
}

std::string sensorConfigYaml(const sim::SensorConfig& c) {
  std::ostringstream os;
  const sim::CameraRigConfig& k = c.camera;
  os << "camera:\n";
  line(os, 2, "enabled", k.enabled);
  line(os, 2, "width_px", k.width_px);
  line(os, 2, "height_px", k.height_px);
  line(os, 2, "fx_px", k.fx_px);
  line(os, 2, "fy_px", k.fy_px);
  line(os, 2, "cx_px", k.cx_px);
  line(os, 2, "cy_px", k.cy_px);
  line(os, 2, "rate_hz", k.rate_hz);
  line(os, 2, "baseline_m", k.baseline_m);
  line(os, 2, "p_base_cam0_m", k.p_base_cam0_m);
  line(os, 2, "pitch_down_deg", k.pitch_down_deg);
  line(os, 2, "yaw_left_deg", k.yaw_left_deg);
  line(os, 2, "roll_deg", k.roll_deg);
  line(os, 2, "exposure_s", k.exposure_s);
  line(os, 2, "blur_samples", k.blur_samples);
  line(os, 2, "pixel_noise_std", k.pixel_noise_std);
  const sim::ImuConfig& i = c.imu;
  os << "imu:\n";
  line(os, 2, "rate_hz", i.rate_hz);
  line(os, 2, "min_internal_rate_hz", i.min_internal_rate_hz);
  line(os, 2, "lowpass_cutoff_hz", i.lowpass_cutoff_hz);
  line(os, 2, "lowpass_half_width_s", i.lowpass_half_width_s);
  line(os, 2, "gyro_noise_density", i.gyro_noise_density);
  line(os, 2, "accel_noise_density", i.accel_noise_density);
  line(os, 2, "gyro_random_walk", i.gyro_random_walk);
  line(os, 2, "accel_random_walk", i.accel_random_walk);
  line(os, 2, "gyro_bias_initial_rad_s", i.gyro_bias_initial_rad_s);
  line(os, 2, "accel_bias_initial_m_s2", i.accel_bias_initial_m_s2);
  line(os, 2, "gravity_m_s2", i.gravity_m_s2);
  os << "  vibration:\n";
  line(os, 4, "amplitude_m_s2", i.vibration.amplitude_m_s2);
  line(os, 4, "frequency_hz", i.vibration.frequency_hz);
  line(os, 4, "decay_time_s", i.vibration.decay_time_s);
  line(os, 4, "amplitude_jitter", i.vibration.amplitude_jitter);
  line(os, 4, "lateral_ratio", i.vibration.lateral_ratio);
  os << "encoders:\n";
  line(os, 2, "rate_hz", c.encoders.rate_hz);
  line(os, 2, "position_noise_rad", c.encoders.position_noise_rad);
  line(os, 2, "velocity_noise_rad_s", c.encoders.velocity_noise_rad_s);
  line(os, 2, "foot_force_noise_N", c.encoders.foot_force_noise_N);
  os << "ground_truth:\n";
  line(os, 2, "rate_hz", c.ground_truth.rate_hz);
  os << "start_time_ns: " << io::numberText(static_cast<std::int64_t>(c.start_time_ns)) << '\n';
  return os.str();
}

}  // namespace walkvio::sim
