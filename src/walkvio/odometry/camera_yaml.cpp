#include "walkvio/odometry/camera_yaml.hpp"

#include <filesystem>

#include "walkvio/core/errors.hpp"
#include "walkvio/io/sensor_yaml_keys.hpp"
#include "walkvio/io/yaml_reader.hpp"

namespace walkvio::odometry {

using io::YamlNode;

namespace {

namespace key = io::sensor_yaml;

constexpr double kRigidTolerance = 1e-6;  // |R^T R - I| and the bottom row of T_BS

/// T_BS as {cols: 4, rows: 4, data: [16 numbers, row major]}, checked to be rigid.
Se3 rigidTransform(const YamlNode& node) {
  const Eigen::Matrix4d T = node.rowsColsData<4, 4>();
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  const double bottom = (T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm();
  if (orthonormality > kRigidTolerance || bottom > kRigidTolerance || R.determinant() < 0.0) {
    node.child("data").fail(
        "not a rigid transform (rotation not orthonormal or bottom row not 0 0 0 1)");
  }
  return Se3(R, T.topRightCorner<3, 1>());
}

vision::DistortionModel eurocDistortion(const YamlNode& root) {
  const std::string name = root.get<std::string>(key::kDistortionModel);
  if (name == "radial-tangential" || name == "radtan") {
    return vision::DistortionModel::kRadialTangential;
  }
  if (name == "equidistant" || name == "equi") return vision::DistortionModel::kEquidistant;
  if (name == "none") return vision::DistortionModel::kNone;
  root.child(key::kDistortionModel)
      .fail("unsupported model '" + name + "' (radial-tangential, equidistant or none)");
}

vision::CameraModel checkedModel(const YamlNode& node, const vision::CameraIntrinsics& k) {
  try {
    return vision::CameraModel(k);
  } catch (const InvalidArgument& e) {
    node.fail(e.what());
  }
}

}  // namespace

vision::CameraCalibration readEurocCameraYaml(const std::string& path) {
  const YamlNode root = YamlNode::loadOpenCvFile(path);

  vision::CameraCalibration calibration;
  calibration.name = std::filesystem::path(path).parent_path().filename().string();
  calibration.T_body_cam = rigidTransform(root.required(key::kTBS));
  calibration.rate_hz = root.get<double>(key::kRateHz);
  if (!(calibration.rate_hz > 0.0)) root.child(key::kRateHz).fail("expected a positive rate");

  const std::string model = root.get<std::string>(key::kCameraModel);
  if (model != "pinhole") {
    root.child(key::kCameraModel).fail("unsupported model '" + model + "' (pinhole)");
  }

  vision::CameraIntrinsics& k = calibration.intrinsics;
  const auto resolution = root.get<std::array<int, 2>>(key::kResolution);
  k.width = resolution[0];
  k.height = resolution[1];
  const auto intrinsics = root.get<std::array<double, 4>>(key::kIntrinsics);
  k.fx = intrinsics[0];
  k.fy = intrinsics[1];
  k.cx = intrinsics[2];
  k.cy = intrinsics[3];
  k.model = eurocDistortion(root);
  const auto coefficients = root.get<std::array<double, 4>>(key::kDistortionCoefficients);
  for (std::size_t i = 0; i < 4; ++i) k.distortion[i] = coefficients[i];
  checkedModel(root.child(key::kIntrinsics), k);
  return calibration;
}

vision::CameraCalibration readVinsCameraYaml(const std::string& path) {
  const YamlNode root = YamlNode::loadOpenCvFile(path);

  vision::CameraCalibration calibration;
  calibration.name = root.get<std::string>("camera_name");
  vision::CameraIntrinsics& k = calibration.intrinsics;
  k.width = root.get<int>("image_width");
  k.height = root.get<int>("image_height");
  const std::string model = root.get<std::string>("model_type");
  const YamlNode projection = root.child("projection_parameters");
  if (model == "PINHOLE") {
    root.required("distortion_parameters").requireMap();
    root.required("projection_parameters").requireMap();
    const YamlNode distortion = root.child("distortion_parameters");
    k.model = vision::DistortionModel::kRadialTangential;
    k.distortion = {distortion.get<double>("k1"), distortion.get<double>("k2"),
                    distortion.get<double>("p1"), distortion.get<double>("p2")};
    k.fx = projection.get<double>("fx");
    k.fy = projection.get<double>("fy");
    k.cx = projection.get<double>("cx");
    k.cy = projection.get<double>("cy");
  } else if (model == "KANNALA_BRANDT") {
    root.required("projection_parameters").requireMap();
    k.model = vision::DistortionModel::kEquidistant;
    // camodocal's k2..k5 are the equidistant k1..k4; mu, mv, u0, v0 are fx, fy, cx, cy.
    k.distortion = {projection.get<double>("k2"), projection.get<double>("k3"),
                    projection.get<double>("k4"), projection.get<double>("k5")};
    k.fx = projection.get<double>("mu");
    k.fy = projection.get<double>("mv");
    k.cx = projection.get<double>("u0");
    k.cy = projection.get<double>("v0");
  } else {
    root.child("model_type")
        .fail("unsupported model '" + model + "' (PINHOLE or KANNALA_BRANDT)");
  }
  checkedModel(projection, k);
  return calibration;
}

}  // namespace walkvio::odometry
