// Message conversions of the ROS module: image encodings to 8-bit gray, stamps, the
// JointState mapping, CameraInfo, and the ros config file round trip.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "walkvio/core/errors.hpp"
#include "walkvio/ros/messages.hpp"
#include "walkvio/ros/ros_config.hpp"

namespace walkvio::ros {
namespace {

sensor_msgs::Image imageMsg(const std::string& encoding, int width, int height, int channels,
                            int bytes_per_channel) {
  sensor_msgs::Image m;
  m.encoding = encoding;
  m.width = static_cast<std::uint32_t>(width);
  m.height = static_cast<std::uint32_t>(height);
  m.step = static_cast<std::uint32_t>(width * channels * bytes_per_channel);
  m.data.assign(static_cast<std::size_t>(m.step) * m.height, 0);
  return m;
}

TEST(RosMessages, StampsRoundTripExactly) {
  for (const TimeNs t : {TimeNs{0}, TimeNs{1}, TimeNs{1'403'636'579'763'555'584}, TimeNs{999'999'999}}) {
    EXPECT_EQ(toNs(toRosTime(t)), t);
  }
  EXPECT_THROW(toRosTime(-1), InvalidArgument);
}

TEST(RosMessages, Mono8IsCopiedAndRowPaddingSkipped) {
  sensor_msgs::Image m = imageMsg("mono8", 3, 2, 1, 1);
  m.step = 4;  // one byte of padding per row
  m.data = {1, 2, 3, 99, 4, 5, 6, 99};
  const cv::Mat g = grayFromImageMsg(m);
  ASSERT_EQ(g.type(), CV_8UC1);
  EXPECT_EQ(g.at<std::uint8_t>(0, 2), 3);
  EXPECT_EQ(g.at<std::uint8_t>(1, 0), 4);
  EXPECT_EQ(g.at<std::uint8_t>(1, 2), 6);
}

TEST(RosMessages, Mono16IsScaledTo8BitInBothByteOrders) {
  sensor_msgs::Image m = imageMsg("mono16", 2, 1, 1, 2);
  const std::uint16_t v[2] = {0x8000, 0xFF00};  // 128, 255 after / 256
  std::memcpy(m.data.data(), v, 4);
  cv::Mat g = grayFromImageMsg(m);
  EXPECT_EQ(g.at<std::uint8_t>(0, 0), 128);
  EXPECT_EQ(g.at<std::uint8_t>(0, 1), 255);
  m.is_bigendian = 1;
  m.data = {0x80, 0x00, 0x40, 0x00};  // big endian 0x8000, 0x4000
  g = grayFromImageMsg(m);
  EXPECT_EQ(g.at<std::uint8_t>(0, 0), 128);
  EXPECT_EQ(g.at<std::uint8_t>(0, 1), 64);
}

TEST(RosMessages, ColourEncodingsRespectChannelOrder) {
  sensor_msgs::Image rgb = imageMsg("rgb8", 1, 1, 3, 1);
  rgb.data = {255, 0, 0};  // pure red
  sensor_msgs::Image bgr = imageMsg("bgr8", 1, 1, 3, 1);
  bgr.data = {255, 0, 0};  // pure blue
  const int red = grayFromImageMsg(rgb).at<std::uint8_t>(0, 0);
  const int blue = grayFromImageMsg(bgr).at<std::uint8_t>(0, 0);
  EXPECT_NEAR(red, 76, 1);   // 0.299 * 255
  EXPECT_NEAR(blue, 29, 1);  // 0.114 * 255
}

TEST(RosMessages, BadImagesAreRejected) {
  EXPECT_THROW(grayFromImageMsg(imageMsg("32FC1", 2, 2, 1, 4)), InvalidArgument);
  sensor_msgs::Image short_data = imageMsg("mono8", 4, 4, 1, 1);
  short_data.data.resize(10);
  EXPECT_THROW(grayFromImageMsg(short_data), InvalidArgument);
  sensor_msgs::CompressedImage c;
  c.format = "png";
  c.data = {1, 2, 3};
  EXPECT_THROW(grayFromCompressedMsg(c), InvalidArgument);
}

TEST(RosMessages, CompressedPngDecodesLosslessly) {
  cv::Mat img(5, 7, CV_8UC1);
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c) img.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(r * 31 + c * 7);
  sensor_msgs::CompressedImage m;
  m.format = "mono8; png compressed";
  ASSERT_TRUE(cv::imencode(".png", img, m.data));
  const cv::Mat back = grayFromCompressedMsg(m);
  EXPECT_EQ(cv::countNonZero(back != img), 0);
}

TEST(RosMessages, CameraInfoRoundTrip) {
  vision::CameraIntrinsics k;
  k.width = 752;
  k.height = 480;
  k.fx = 458.654;
  k.fy = 457.296;
  k.cx = 367.215;
  k.cy = 248.375;
  k.model = vision::DistortionModel::kRadialTangential;
  k.distortion = {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05};
  const vision::CameraIntrinsics back = intrinsicsFromCameraInfo(toCameraInfoMsg(k, 5, "cam0"));
  EXPECT_EQ(back.width, 752);
  EXPECT_EQ(back.fx, k.fx);
  EXPECT_EQ(back.cy, k.cy);
  EXPECT_EQ(back.model, vision::DistortionModel::kRadialTangential);
  EXPECT_EQ(back.distortion[3], k.distortion[3]);
  sensor_msgs::CameraInfo bad = toCameraInfoMsg(k, 5, "cam0");
  bad.D = {0.1, 0.0, 0.0, 0.0, 0.3};  // k3 != 0: not representable
  EXPECT_THROW(intrinsicsFromCameraInfo(bad), InvalidArgument);
}

TEST(JointMapper, NamesIndicesForcesAndContacts) {
  RosConfig cfg = defaultRosConfig();
  cfg.joint_names = {{"j_b", -1}, {"", 0}};  // robot joint 0 is "j_b", joint 1 is entry 0
  for (int l = 0; l < kNumLegs; ++l) cfg.foot_forces[static_cast<std::size_t>(l)] = {{"", 2 + l}};
  JointMapper mapper(cfg, {"first", "second"});
  sensor_msgs::JointState m;
  m.header.stamp = toRosTime(42);
  m.name = {"j_a", "j_b", "f0", "f1", "f2", "f3"};
  m.position = {0.1, 0.2, 1.0, 0.0, 1.0, 0.0};
  m.velocity = {1.1, 1.2, 0, 0, 0, 0};
  m.effort = {0, 0, 10.0, 20.0, 30.0, 40.0};
  const JointState j = mapper.joints(m);
  EXPECT_EQ(j.t_ns, 42);
  ASSERT_EQ(j.position_rad.size(), 2);
  EXPECT_EQ(j.position_rad[0], 0.2);
  EXPECT_EQ(j.position_rad[1], 0.1);
  EXPECT_EQ(j.velocity_rad_s[0], 1.2);
  const FootForces f = mapper.forces(m);
  EXPECT_TRUE(f.magnitude_only);
  EXPECT_EQ(f.force_body_N[3].z(), 40.0);
  m.name = {"j_a", "j_c", "LF", "RF", "LH", "RH"};
  EXPECT_THROW(mapper.joints(m), InvalidArgument);
  const ContactState c = mapper.contacts(m);  // default entries LF RF LH RH, position >= 0.5
  EXPECT_TRUE(c.in_contact[0]);
  EXPECT_FALSE(c.in_contact[1]);
  EXPECT_TRUE(c.in_contact[2]);
  m.effort.resize(3);
  EXPECT_THROW(mapper.forces(m), InvalidArgument);
}

TEST(RosConfig, WriteThenLoadGivesTheSameConfig) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "walkvio_ros_cfg_test";
  std::filesystem::create_directories(dir / "calib");
  RosConfig cfg = defaultRosConfig();
  cfg.topics.cam0 = "/stereo/left/compressed";
  cfg.topics.contacts = "";
  cfg.joint_names = {{"LF_HAA", -1}, {"", 7}};
  cfg.calibration_dir = (dir / "calib").string();
  cfg.robot = "anymal_c";
  cfg.world_frame = "odom";
  const std::string path = (dir / "x.ros.yaml").string();
  writeRosConfig(path, cfg);
  const RosConfig back = loadRosConfig(path);
  EXPECT_EQ(back.topics.cam0, "/stereo/left/compressed");
  EXPECT_EQ(back.topics.contacts, "");
  EXPECT_EQ(back.topics.imu, cfg.topics.imu);
  ASSERT_EQ(back.joint_names.size(), 2u);
  EXPECT_EQ(back.joint_names[0].name, "LF_HAA");
  EXPECT_EQ(back.joint_names[1].index, 7);
  EXPECT_EQ(back.foot_forces[2][1].name, "LH_fy");
  EXPECT_EQ(back.calibration_dir, cfg.calibration_dir);
  EXPECT_EQ(back.robot, "anymal_c");
  EXPECT_EQ(back.world_frame, "odom");
  std::filesystem::remove_all(dir);
}

TEST(RosConfig, UnknownKeysAndMissingFilesNameTheFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "walkvio_ros_cfg_bad";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bad.yaml").string();
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("topics:\n  imu_topic: /imu\n", f);
  std::fclose(f);
  try {
    loadRosConfig(path);
    FAIL() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("topics.imu_topic"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadRosConfig((dir / "none.yaml").string()), ParseError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace walkvio::ros
