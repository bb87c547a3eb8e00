#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/fixtures.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/odometry/camera_yaml.hpp"

namespace walkvio::odometry {
namespace {

namespace fs = std::filesystem;

const fs::path kEuroc = walkvio::testing::fixturesDir() / "euroc_v101_micro" / "mav0";

// A EuRoC-style sensor.yaml written by this test, with the OpenCV directive line.
std::string eurocText(const std::string& t_bs_data, const std::string& intrinsics,
                      const std::string& distortion_model = "radial-tangential") {
  return "%YAML:1.0\n"
         "sensor_type: camera\n"
         "T_BS:\n  cols: 4\n  rows: 4\n  data: [" +
         t_bs_data +
         "]\n"
         "rate_hz: 30\n"
         "resolution: [640, 480]\n"
         "camera_model: pinhole\n" +
         intrinsics + "distortion_model: " + distortion_model +
         "\n"
         "distortion_coefficients: [-0.1, 0.01, 0.001, -0.002]\n";
}

const std::string kIdentity = "1, 0, 0, 0.1, 0, 1, 0, 0.2, 0, 0, 1, 0.3, 0, 0, 0, 1";
const std::string kIntrinsics = "intrinsics: [400.0, 401.0, 320.0, 240.0]\n";

fs::path writeFile(const std::string& test, const std::string& name, const std::string& text) {
  return walkvio::testing::writeTempFile(test, fs::path("cam0") / name, text);
}

template <typename Fn>
void expectConfigError(Fn fn, const std::string& key) {
  try {
    fn();
    ADD_FAILURE() << "no ConfigError for key " << key;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(".yaml"), std::string::npos) << e.what();
  }
}

TEST(EurocCameraYaml, ReadsTheFixtureCalibration) {
  WALKVIO_REQUIRE_FIXTURE(kEuroc);
  const auto cam0 = readEurocCameraYaml((kEuroc / "cam0" / "sensor.yaml").string());
  EXPECT_EQ(cam0.name, "cam0");
  EXPECT_EQ(cam0.intrinsics.width, 752);
  EXPECT_EQ(cam0.intrinsics.height, 480);
  EXPECT_DOUBLE_EQ(cam0.intrinsics.fx, 458.654);
  EXPECT_DOUBLE_EQ(cam0.intrinsics.fy, 457.296);
  EXPECT_DOUBLE_EQ(cam0.intrinsics.cx, 367.215);
  EXPECT_DOUBLE_EQ(cam0.intrinsics.cy, 248.375);
  EXPECT_EQ(cam0.intrinsics.model, vision::DistortionModel::kRadialTangential);
  EXPECT_DOUBLE_EQ(cam0.intrinsics.distortion[0], -0.28340811);
  EXPECT_DOUBLE_EQ(cam0.intrinsics.distortion[3], 1.76187114e-05);
  EXPECT_DOUBLE_EQ(cam0.rate_hz, 20.0);
  ASSERT_TRUE(cam0.T_body_cam.has_value());
  EXPECT_NEAR(cam0.T_body_cam->translation().x(), -0.0216401454975, 1e-12);
  EXPECT_NEAR(cam0.T_body_cam->rotation()(1, 0), 0.999557249008, 1e-9);
  const auto cam1 = readEurocCameraYaml((kEuroc / "cam1" / "sensor.yaml").string());
  EXPECT_EQ(cam1.name, "cam1");
  EXPECT_DOUBLE_EQ(cam1.intrinsics.cx, 379.999);
}

TEST(EurocCameraYaml, ReadsEquidistantAndOwnFiles) {
  const auto path =
      writeFile("euroc_equi", "sensor.yaml", eurocText(kIdentity, kIntrinsics, "equidistant"));
  const auto c = readEurocCameraYaml(path.string());
  EXPECT_EQ(c.intrinsics.model, vision::DistortionModel::kEquidistant);
  EXPECT_DOUBLE_EQ(c.intrinsics.fy, 401.0);
  EXPECT_DOUBLE_EQ(c.intrinsics.distortion[2], 0.001);
  EXPECT_NEAR(c.T_body_cam->translation().z(), 0.3, 1e-15);
  EXPECT_DOUBLE_EQ(c.rate_hz, 30.0);
}

TEST(EurocCameraYaml, ErrorsNameTheFileAndKey) {
  const std::string test = "euroc_errors";
  expectConfigError(
      [&] { readEurocCameraYaml(writeFile(test, "a.yaml", eurocText(kIdentity, "")).string()); },
      "intrinsics");
  expectConfigError(
      [&] {
        readEurocCameraYaml(
            writeFile(test, "b.yaml", eurocText(kIdentity, "intrinsics: [400, 401, 320]\n"))
                .string());
      },
      "intrinsics");
  expectConfigError(
      [&] {
        readEurocCameraYaml(writeFile(test, "c.yaml", eurocText("1, 0, 0", kIntrinsics)).string());
      },
      "T_BS.data");
  expectConfigError(
      [&] {
        const std::string scaled = "2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1";
        readEurocCameraYaml(writeFile(test, "d.yaml", eurocText(scaled, kIntrinsics)).string());
      },
      "T_BS.data");
  expectConfigError(
      [&] {
        readEurocCameraYaml(
            writeFile(test, "e.yaml", eurocText(kIdentity, kIntrinsics, "fov")).string());
      },
      "distortion_model");
  expectConfigError(
      [&] {
        readEurocCameraYaml(
            writeFile(test, "f.yaml", eurocText(kIdentity, "intrinsics: [-4, 401, 320, 240]\n"))
                .string());
      },
      "intrinsics");
  EXPECT_THROW(readEurocCameraYaml((walkvio::testing::makeTempDir(test) / "none.yaml").string()),
               ParseError);
  EXPECT_THROW(readEurocCameraYaml(writeFile(test, "g.yaml", "%YAML:1.0\nT_BS: [1, 2\n").string()),
               ParseError);
}

const std::string kVinsPinhole =
    "%YAML:1.0\n---\n"
    "model_type: PINHOLE\n"
    "camera_name: camera\n"
    "image_width: 752\n"
    "image_height: 480\n"
    "distortion_parameters:\n"
    "   k1: -2.9e-01\n   k2: 8.2e-02\n   p1: 5.3e-05\n   p2: -1.5e-04\n"
    "projection_parameters:\n"
    "   fx: 4.61e+02\n   fy: 4.60e+02\n   cx: 3.63e+02\n   cy: 2.48e+02\n";

const std::string kVinsKannalaBrandt =
    "%YAML:1.0\n---\n"
    "model_type: KANNALA_BRANDT\n"
    "camera_name: fisheye\n"
    "image_width: 848\n"
    "image_height: 800\n"
    "projection_parameters:\n"
    "   k2: -0.011\n   k3: 0.048\n   k4: -0.046\n   k5: 0.009\n"
    "   mu: 286.2\n   mv: 286.4\n   u0: 416.9\n   v0: 403.7\n";

TEST(VinsCameraYaml, ReadsPinholeAndKannalaBrandt) {
  const auto pinhole = readVinsCameraYaml(writeFile("vins", "pinhole.yaml", kVinsPinhole).string());
  EXPECT_EQ(pinhole.name, "camera");
  EXPECT_FALSE(pinhole.T_body_cam.has_value());
  EXPECT_EQ(pinhole.intrinsics.width, 752);
  EXPECT_EQ(pinhole.intrinsics.model, vision::DistortionModel::kRadialTangential);
  EXPECT_DOUBLE_EQ(pinhole.intrinsics.fx, 461.0);
  EXPECT_DOUBLE_EQ(pinhole.intrinsics.cy, 248.0);
  EXPECT_DOUBLE_EQ(pinhole.intrinsics.distortion[3], -1.5e-4);

  const auto kb = readVinsCameraYaml(writeFile("vins", "kb.yaml", kVinsKannalaBrandt).string());
  EXPECT_EQ(kb.name, "fisheye");
  EXPECT_EQ(kb.intrinsics.model, vision::DistortionModel::kEquidistant);
  EXPECT_DOUBLE_EQ(kb.intrinsics.distortion[0], -0.011);
  EXPECT_DOUBLE_EQ(kb.intrinsics.distortion[3], 0.009);
  EXPECT_DOUBLE_EQ(kb.intrinsics.fx, 286.2);
  EXPECT_DOUBLE_EQ(kb.intrinsics.cy, 403.7);
}

TEST(VinsCameraYaml, ErrorsNameTheFileAndKey) {
  std::string text = kVinsPinhole;
  text.replace(text.find("   fy: 4.60e+02\n"), 16, "");
  expectConfigError([&] { readVinsCameraYaml(writeFile("vins_e", "a.yaml", text).string()); },
                    "projection_parameters.fy");
  text = kVinsPinhole;
  text.replace(text.find("PINHOLE"), 7, "MEI");
  expectConfigError([&] { readVinsCameraYaml(writeFile("vins_e", "b.yaml", text).string()); },
                    "model_type");
  text = kVinsPinhole;
  text.replace(text.find("752"), 3, "wide");
  expectConfigError([&] { readVinsCameraYaml(writeFile("vins_e", "c.yaml", text).string()); },
                    "image_width");
  text = kVinsKannalaBrandt;
  text.replace(text.find("   mu: 286.2\n"), 13, "");
  expectConfigError([&] { readVinsCameraYaml(writeFile("vins_e", "d.yaml", text).string()); },
                    "projection_parameters.mu");
  EXPECT_THROW(readVinsCameraYaml((walkvio::testing::makeTempDir("vins_e") / "x.yaml").string()),
               ParseError);
  EXPECT_THROW(readVinsCameraYaml(writeFile("vins_e", "e.yaml", "%YAML:1.0\n: : [\n").string()),
               ParseError);
}

TEST(VinsCameraYaml, RefusesAMalformedDirectiveOnLineOne) {
  // Found by fuzzing (fuzz_sensor_yaml, timeout): cv::FileStorage looped forever on a directive
  // run into the next key. The file is now read by yaml-cpp and the directive checked first.
  std::string text = kVinsKannalaBrandt;
  text.replace(0, text.find('\n') + 1, "%YAML:1.0jection_parameters:\n");
  try {
    readVinsCameraYaml(writeFile("vins_d", "d.yaml", text).string());
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("d.yaml:1: malformed YAML directive"), std::string::npos)
        << e.what();
  }
  // The standard form of the directive is accepted too.
  text = kVinsKannalaBrandt;
  text.replace(0, text.find('\n') + 1, "%YAML 1.2\n");
  EXPECT_DOUBLE_EQ(readVinsCameraYaml(writeFile("vins_d", "s.yaml", text).string()).intrinsics.fx,
                   286.2);
}

}  // namespace
}  // namespace walkvio::odometry
