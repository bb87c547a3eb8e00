#include "walkvio/odometry/camera_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "walkvio/core/errors.hpp"
#include "walkvio/io/opencv_yaml.hpp"

namespace walkvio::odometry {
namespace {

constexpr double kRigidTolerance = 1e-6;  // |R^T R - I| and the bottom row of T_BS

// yaml-cpp access naming file and key in every error (EuRoC and VINS-Fusion files).
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(file_, key, what);
  }

  YAML::Node require(const YAML::Node& map, const std::string& key) const {
    const YAML::Node node = map[key];
    if (!node) fail(key, "missing key");
    return node;
  }

  std::string string(const YAML::Node& map, const std::string& key) const {
    const YAML::Node node = require(map, key);
    if (!node.IsScalar()) fail(key, "expected a string");
    return node.as<std::string>();
  }

  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "expected a number");
    double value = 0.0;
    if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      fail(key, "expected a finite number, got '" + node.as<std::string>() + "'");
    }
    return value;
  }

  int integer(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "expected an integer");
    int value = 0;
    if (!YAML::convert<int>::decode(node, value)) {
      fail(key, "expected an integer, got '" + node.as<std::string>() + "'");
    }
    return value;
  }

  /// map[name] as `size` numbers; errors name prefix.name.
  std::vector<double> numbers(const YAML::Node& map, const std::string& name, std::size_t size,
                              const std::string& prefix = "") const {
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    const YAML::Node node = map[name];
    if (!node) fail(key, "missing key");
    if (!node.IsSequence() || node.size() != size) {
      fail(key, "expected a list of " + std::to_string(size) + " numbers");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < size; ++i) {
      out.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  Se3 transform(const YAML::Node& map, const std::string& key) const {
    const YAML::Node node = require(map, key);
    if (!node.IsMap()) fail(key, "expected a map {cols, rows, data}");
    if (integer(require(node, "rows"), key + ".rows") != 4 ||
        integer(require(node, "cols"), key + ".cols") != 4) {
      fail(key, "expected rows: 4 and cols: 4");
    }
    const std::vector<double> data = numbers(node, "data", 16, key);
    Eigen::Matrix4d T;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) T(r, c) = data[static_cast<std::size_t>(4 * r + c)];
    }
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
    const double bottom = (T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm();
    if (orthonormality > kRigidTolerance || bottom > kRigidTolerance || R.determinant() < 0.0) {
      fail(key + ".data",
           "not a rigid transform (rotation not orthonormal or bottom row not 0 0 0 1)");
    }
    return Se3(R, T.topRightCorner<3, 1>());
  }

 private:
  std::string file_;
};

vision::DistortionModel eurocDistortion(const YamlReader& reader, const std::string& name) {
  if (name == "radial-tangential" || name == "radtan") {
    return vision::DistortionModel::kRadialTangential;
  }
  if (name == "equidistant" || name == "equi") return vision::DistortionModel::kEquidistant;
  if (name == "none") return vision::DistortionModel::kNone;
  reader.fail("distortion_model",
              "unsupported model '" + name + "' (radial-tangential, equidistant or none)");
}

vision::CameraModel checkedModel(const std::string& path, const vision::CameraIntrinsics& k,
                                 const std::string& key) {
  try {
    return vision::CameraModel(k);
  } catch (const InvalidArgument& e) {
    throw ConfigError(path, key, e.what());
  }
}

}  // namespace

vision::CameraCalibration readEurocCameraYaml(const std::string& path) {
  const YAML::Node root = io::loadOpenCvYaml(path);
  const YamlReader reader(path);

  vision::CameraCalibration calibration;
  calibration.name = std::filesystem::path(path).parent_path().filename().string();
  calibration.T_body_cam = reader.transform(root, "T_BS");
  calibration.rate_hz = reader.number(reader.require(root, "rate_hz"), "rate_hz");
  if (!(calibration.rate_hz > 0.0)) reader.fail("rate_hz", "expected a positive rate");

  const std::string model = reader.string(root, "camera_model");
  if (model != "pinhole")
    reader.fail("camera_model", "unsupported model '" + model + "' (pinhole)");

  vision::CameraIntrinsics& k = calibration.intrinsics;
  const YAML::Node resolution = reader.require(root, "resolution");
  if (!resolution.IsSequence() || resolution.size() != 2) {
    reader.fail("resolution", "expected [width, height]");
  }
  k.width = reader.integer(resolution[0], "resolution[0]");
  k.height = reader.integer(resolution[1], "resolution[1]");
  const std::vector<double> intrinsics = reader.numbers(root, "intrinsics", 4);
  k.fx = intrinsics[0];
  k.fy = intrinsics[1];
  k.cx = intrinsics[2];
  k.cy = intrinsics[3];
  k.model = eurocDistortion(reader, reader.string(root, "distortion_model"));
  const std::vector<double> coefficients = reader.numbers(root, "distortion_coefficients", 4);
  for (std::size_t i = 0; i < 4; ++i) k.distortion[i] = coefficients[i];
  checkedModel(path, k, "intrinsics");
  return calibration;
}

vision::CameraCalibration readVinsCameraYaml(const std::string& path) {
  const YAML::Node root = io::loadOpenCvYaml(path);
  const YamlReader reader(path);
  const auto group = [&](const std::string& name) {
    const YAML::Node node = reader.require(root, name);
    if (!node.IsMap()) reader.fail(name, "expected a map");
    return node;
  };
  // group.name as a number; errors name "group.name".
  const auto number = [&](const YAML::Node& map, const std::string& group_name,
                          const std::string& name) {
    const std::string key = group_name + "." + name;
    const YAML::Node node = map[name];
    if (!node) reader.fail(key, "missing key");
    return reader.number(node, key);
  };

  vision::CameraCalibration calibration;
  calibration.name = reader.string(root, "camera_name");
  vision::CameraIntrinsics& k = calibration.intrinsics;
  k.width = reader.integer(reader.require(root, "image_width"), "image_width");
  k.height = reader.integer(reader.require(root, "image_height"), "image_height");
  const std::string model = reader.string(root, "model_type");
  if (model == "PINHOLE") {
    const std::string d = "distortion_parameters";
    const std::string p = "projection_parameters";
    const YAML::Node distortion = group(d);
    const YAML::Node projection = group(p);
    k.model = vision::DistortionModel::kRadialTangential;
    k.distortion = {number(distortion, d, "k1"), number(distortion, d, "k2"),
                    number(distortion, d, "p1"), number(distortion, d, "p2")};
    k.fx = number(projection, p, "fx");
    k.fy = number(projection, p, "fy");
    k.cx = number(projection, p, "cx");
    k.cy = number(projection, p, "cy");
  } else if (model == "KANNALA_BRANDT") {
    const std::string p = "projection_parameters";
    const YAML::Node projection = group(p);
    k.model = vision::DistortionModel::kEquidistant;
    k.distortion = {number(projection, p, "k2"), number(projection, p, "k3"),
                    number(projection, p, "k4"), number(projection, p, "k5")};
    k.fx = number(projection, p, "mu");
    k.fy = number(projection, p, "mv");
    k.cx = number(projection, p, "u0");
    k.cy = number(projection, p, "v0");
  } else {
    reader.fail("model_type", "unsupported model '" + model + "' (PINHOLE or KANNALA_BRANDT)");
  }
  checkedModel(path, k, "projection_parameters");
  return calibration;
}

}  // namespace walkvio::odometry
