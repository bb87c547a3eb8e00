#include "walkvio/io/imu_csv.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/io/text_table.hpp"

namespace walkvio::io {

std::vector<ImuSample> readEurocImu(const std::string& path, ImuReadReport* report) {
  ImuReadReport local;
  ImuReadReport& r = report != nullptr ? *report : local;
  std::vector<ImuSample> samples;
  for (const TableRow& row : readTable(path, Separator::kComma)) {
    requireColumns(row, 7, path);
    ImuSample s;
    s.t_ns = parseInt64(row.fields[0], path, row.line, 1);
    double v[6];
    bool finite = true;
    for (int c = 0; c < 6; ++c) {
      const std::string& f = row.fields[static_cast<std::size_t>(c + 1)];
      if (f == "nan" || f == "NaN" || f == "inf" || f == "-inf" || f == "-nan") {
        finite = false;
        break;
      }
      v[c] = parseDouble(f, path, row.line, static_cast<std::size_t>(c + 2));
    }
    if (!finite) {
      ++r.skipped_non_finite;
      log::warn("{}:{}: non-finite IMU sample skipped", path, row.line);
      continue;
    }
    if (!samples.empty() && s.t_ns <= samples.back().t_ns) {
      ++r.skipped_out_of_order;
      log::warn("{}:{}: IMU stamp not after the previous one, sample skipped", path, row.line);
      continue;
    }
    s.gyro_rad_s = Eigen::Vector3d(v[0], v[1], v[2]);
    s.accel_m_s2 = Eigen::Vector3d(v[3], v[4], v[5]);
    samples.push_back(s);
  }
  return samples;
}

std::optional<imu::ImuNoise> readEurocImuNoise(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path);
  std::stringstream text;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("%YAML", 0) == 0) continue;  // OpenCV's directive, not YAML 1.2
    text << line << "\n";
  }
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw ParseError(path, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
  const auto get = [&](const char* key) {
    const YAML::Node n = root[key];
    if (!n) throw ConfigError(path, key, "missing");
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(path, key, "not a number");
    }
  };
  imu::ImuNoise noise;
  noise.gyro_noise_density = get("gyroscope_noise_density");
  noise.gyro_random_walk = get("gyroscope_random_walk");
  noise.accel_noise_density = get("accelerometer_noise_density");
  noise.accel_random_walk = get("accelerometer_random_walk");
  return noise;
}

}  // namespace walkvio::io
