#pragma once
// One estimator run (design sections 5, 6): a measurement source (the calibration, the IMU, leg and
// image streams) is fed in time order to the estimator in the requested mode, and the trajectory and
// per-frame statistics are collected. `walkvio run` and `walkvio bench` call it on dataset folders;
// the ROS module (src/walkvio/ros) builds the same MeasurementSource from a bag, so the run loop
// is shared and this module knows nothing of ROS.
//
// Modes (the paper's three systems plus a camera-less one):
//   vio           stereo-inertial (VINS-Fusion baseline)
//   vio-leg       + leg kinematic factors with a fixed weight (the paper's second baseline)
//   walk-vio      + leg factors weighted by Gamma from the walking motion (the paper's method)
//   leg-inertial  IMU and leg factors only; images are ignored or absent

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "walkvio/core/types.hpp"
#include "walkvio/estimator/vio_pipeline.hpp"
#include "walkvio/imu/imu_noise.hpp"
#include "walkvio/legs/contact_detector.hpp"
#include "walkvio/legs/robot_config.hpp"
#include "walkvio/vision/camera_model.hpp"

namespace walkvio::io {

enum class RunMode { kVio, kVioLeg, kWalkVio, kLegInertial };
std::string toString(RunMode mode);
/// "vio", "vio-leg", "walk-vio", "leg-inertial"; throws InvalidArgument otherwise.
RunMode runModeFromString(const std::string& name);
/// The modes that use leg data.
inline bool usesLegs(RunMode mode) { return mode != RunMode::kVio; }

struct RunRequest {
  std::string dataset;  ///< dataset folder (with mav0/) or a mav0 folder
  RunMode mode = RunMode::kVio;
  std::string config;        ///< estimator config file (ours or VINS-Fusion's); empty: defaults
  std::string robot_config;  ///< robot YAML; empty: config/robots/<leg0 robot_model>.yaml
  std::string data_dir;      ///< folder holding config/ (for robot_config lookup)
  double max_seconds = -1.0;                 ///< stop after this much data; <= 0: all
  bool threaded = false;  ///< front end and estimator in two threads (or config pipeline.threaded)
  /// Frames decoded ahead by a reader thread (FramePrefetcher); 0: decoded in the run's thread.
  std::size_t prefetch_frames = 4;
  std::function<void(double)> on_progress;   ///< fraction of the data processed, in [0, 1]
};

struct RunOutput {
  std::vector<StampedPose> trajectory;  ///< body pose in world at each estimated frame
  std::vector<estimator::PipelineFrame> frames;
  int resets = 0;
  double wall_s = 0.0;  ///< processing wall time
  double data_s = 0.0;  ///< duration of the data processed
};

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

/// What a reader reads: cameras and legs only when the run uses them (a vio run does not need
/// a robot config, a leg-inertial run no images).
struct SourceOptions {
  bool cameras = true;
  bool legs = true;
  std::string robot_config;  ///< robot YAML; empty: config/robots/<leg0 robot_model>.yaml
  std::string data_dir;      ///< folder holding config/ (for robot_config lookup)
};

/// Reads a dataset folder (with mav0/, or a mav0 folder). Images are listed, not loaded.
/// Throws ParseError / ConfigError naming the file for unreadable input, InvalidArgument when
/// requested cameras or legs are absent.
MeasurementSource readDatasetFolder(const std::string& dataset, const SourceOptions& options);

/// The robot config a dataset's leg0/sensor.yaml names: `explicit_path` if not empty, else
/// <data_dir>/config/robots/<stem of robot_model>.yaml. `origin` names the sensor.yaml in errors.
std::string robotConfigPathFor(const std::string& explicit_path, const std::string& robot_model,
                               const std::string& data_dir, const std::string& origin);

/// The settings of a run: the source's calibration and IMU noise (zero densities: the defaults),
/// then request.config (ours or VINS-Fusion's), then the mode's switches, then the source's
/// encoder noise. The ROS node builds its estimator from the same settings.
struct RunSetup {
  estimator::EstimatorOptions options;
  vision::TrackerOptions tracker_options;
  legs::ContactOptions contact_options;
  estimator::PipelineOptions pipeline_options;
};
RunSetup runSetup(const MeasurementSource& source, const RunRequest& request);

/// Runs the estimator over a source (request.dataset is not read). Throws InvalidArgument for a
/// mode the source cannot serve, ConfigError / ParseError for a bad request.config.
RunOutput runMeasurements(const MeasurementSource& source, const RunRequest& request);

/// readDatasetFolder + runMeasurements. Throws ParseError / ConfigError naming the file for
/// unreadable input, InvalidArgument for a mode the data cannot serve (e.g. vio on a sequence
/// without cameras).
RunOutput runDataset(const RunRequest& request);

}  // namespace walkvio::io
