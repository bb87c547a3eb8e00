#pragma once
// Everything one run consumes, whatever it was read from: a dataset folder
// (dataset_folder.hpp) or a rosbag (src/walkvio/ros builds the same struct).

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "walkvio/core/types.hpp"
#include "walkvio/imu/imu_noise.hpp"
#include "walkvio/legs/robot_config.hpp"
#include "walkvio/vision/camera_model.hpp"

namespace walkvio::odometry {

/// The stereo rig of a source; both calibrations carry T_body_cam.
struct StereoCalibration {
  vision::CameraCalibration cam0;
  vision::CameraCalibration cam1;
};

/// Leg data of a source, joints in robot.joint_order.
struct LegSource {
  legs::RobotConfig robot;                  ///< T_body_base of the data already applied
  std::optional<double> encoder_noise_rad;  ///< the data's; used instead of the robot's when > 0
  std::vector<JointState> joints;
  std::vector<ContactState> contacts;  ///< contact flags; empty when the source has none
  std::vector<FootForces> forces;      ///< empty when the source has none
  std::string origin;                  ///< where they came from, for messages (e.g. mav0/leg0)
};

/// A stereo pair loaded on demand: 8-bit gray left and right (left empty: unreadable image).
using StereoPair = std::pair<cv::Mat, cv::Mat>;

/// Everything one run consumes, whatever it was read from (dataset folder, rosbag).
struct MeasurementSource {
  std::string name;  ///< the dataset (folder or bag) for messages
  std::optional<StereoCalibration> cameras;  ///< absent: no cameras (or not requested)
  std::optional<imu::ImuNoise> imu_noise;    ///< the data's noise model, if it has one
  std::string imu_noise_origin;              ///< file or key the noise came from
  std::vector<ImuSample> imu;                ///< increasing stamps
  std::string imu_origin;                    ///< file or topic, for messages
  std::optional<LegSource> legs;             ///< absent: no leg data (or not requested)
  std::vector<TimeNs> frame_stamps;          ///< stereo frames, increasing
  std::string frames_origin;                 ///< file or topic, for messages
  /// Loads frame k of frame_stamps (called once per frame, in order).
  std::function<StereoPair(std::size_t)> load_frame;
};

}  // namespace walkvio::odometry
