#include "walkvio/io/camera_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>
#include <vector>

#include "walkvio/core/errors.hpp"

namespace walkvio::io {
namespace {

constexpr double kRigidTolerance = 1e-6;  // |R^T R - I| and the bottom row of T_BS

std::string readText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// OpenCV writes "%YAML:1.0" as the first line; YAML 1.2 parsers reject it. Blank it out (the
/// line count stays, so yaml-cpp's line numbers still match the file).
std::string dropOpenCvDirective(std::string text) {
  if (text.rfind("%YAML:", 0) == 0) {
    const std::size_t end = text.find('\n');
    text.erase(0, end == std::string::npos ? text.size() : end);
  }
  return text;
}

class EurocReader {
 public:
  explicit EurocReader(std::string file) : file_(std::move(file)) {}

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

vision::DistortionModel eurocDistortion(const EurocReader& reader, const std::string& name) {
  if (name == "radial-tangential" || name == "radtan") {
    return vision::DistortionModel::kRadialTangential;
  }
  if (name == "equidistant" || name == "equi") return vision::DistortionModel::kEquidistant;
  if (name == "none") return vision::DistortionModel::kNone;
  reader.fail("distortion_model",
              "unsupported model '" + name + "' (radial-tangential, equidistant or none)");
}

// cv::FileStorage access for VINS-Fusion files, naming file and key in every error.
class VinsReader {
 public:
  explicit VinsReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(file_, key, what);
  }

  cv::FileNode require(const cv::FileNode& map, const std::string& prefix,
                       const std::string& name) const {
    const cv::FileNode node = map[name];
    if (node.empty() || node.isNone()) fail(join(prefix, name), "missing key");
    return node;
  }

  double number(const cv::FileNode& map, const std::string& prefix, const std::string& name) const {
    const cv::FileNode node = require(map, prefix, name);
    if (!node.isReal() && !node.isInt()) fail(join(prefix, name), "expected a number");
    const double value = node.real();
    if (!std::isfinite(value)) fail(join(prefix, name), "expected a finite number");
    return value;
  }

  int integer(const cv::FileNode& map, const std::string& name) const {
    const cv::FileNode node = require(map, "", name);
    if (!node.isInt()) fail(name, "expected an integer");
    return static_cast<int>(node);
  }

  std::string string(const cv::FileNode& map, const std::string& name) const {
    const cv::FileNode node = require(map, "", name);
    if (!node.isString()) fail(name, "expected a string");
    return node.string();
  }

  cv::FileNode group(const cv::FileNode& map, const std::string& name) const {
    const cv::FileNode node = require(map, "", name);
    if (!node.isMap()) fail(name, "expected a map");
    return node;
  }

 private:
  static std::string join(const std::string& prefix, const std::string& name) {
    return prefix.empty() ? name : prefix + "." + name;
  }

  std::string file_;
};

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
  const std::string text = dropOpenCvDirective(readText(path));
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParseError(path, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
  const EurocReader reader(path);
  if (!root.IsMap()) throw ParseError(path, "expected a YAML map at the top level");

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
  if (!std::filesystem::is_regular_file(path)) throw ParseError(path, "cannot open file");
  cv::FileStorage storage;
  try {
    storage.open(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    throw ParseError(path, "not a readable OpenCV YAML file: " + e.msg);
  } catch (const std::exception& e) {  // OpenCV's parser also lets std::length_error out
    throw ParseError(path, std::string("not a readable OpenCV YAML file: ") + e.what());
  }
  if (!storage.isOpened()) throw ParseError(path, "not a readable OpenCV YAML file");
  const VinsReader reader(path);
  const cv::FileNode root = storage.root();

  vision::CameraCalibration calibration;
  calibration.name = reader.string(root, "camera_name");
  vision::CameraIntrinsics& k = calibration.intrinsics;
  k.width = reader.integer(root, "image_width");
  k.height = reader.integer(root, "image_height");
  const std::string model = reader.string(root, "model_type");
  if (model == "PINHOLE") {
    const cv::FileNode distortion = reader.group(root, "distortion_parameters");
    const cv::FileNode projection = reader.group(root, "projection_parameters");
    const std::string d = "distortion_parameters";
    const std::string p = "projection_parameters";
    k.model = vision::DistortionModel::kRadialTangential;
    k.distortion = {reader.number(distortion, d, "k1"), reader.number(distortion, d, "k2"),
                    reader.number(distortion, d, "p1"), reader.number(distortion, d, "p2")};
    k.fx = reader.number(projection, p, "fx");
    k.fy = reader.number(projection, p, "fy");
    k.cx = reader.number(projection, p, "cx");
    k.cy = reader.number(projection, p, "cy");
  } else if (model == "KANNALA_BRANDT") {
    const cv::FileNode projection = reader.group(root, "projection_parameters");
    const std::string p = "projection_parameters";
    k.model = vision::DistortionModel::kEquidistant;
    k.distortion = {reader.number(projection, p, "k2"), reader.number(projection, p, "k3"),
                    reader.number(projection, p, "k4"), reader.number(projection, p, "k5")};
    k.fx = reader.number(projection, p, "mu");
    k.fy = reader.number(projection, p, "mv");
    k.cx = reader.number(projection, p, "u0");
    k.cy = reader.number(projection, p, "v0");
  } else {
    reader.fail("model_type", "unsupported model '" + model + "' (PINHOLE or KANNALA_BRANDT)");
  }
  checkedModel(path, k, "projection_parameters");
  return calibration;
}

}  // namespace walkvio::io
