#pragma once
// Images, IMU and legs in, body states out: the front end (FeatureTracker) feeding the Estimator,
// with per-frame timings for the stats output. Feed measurements in time order. Without cameras
// (leg-inertial) the estimator is clocked by addBlindFrame.

#include <deque>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>

#include "walkvio/estimator/estimator.hpp"
#include "walkvio/vision/feature_tracker.hpp"

namespace walkvio::estimator {

/// One processed frame with its timings.
struct PipelineFrame {
  FrameResult result;
  double frontend_ms = 0.0;
  double total_ms = 0.0;  ///< front end + estimator for this frame
  int num_tracked = 0;    ///< features tracked from the previous frame
  int num_stereo = 0;
  Eigen::Vector2d mean_pixel_motion = Eigen::Vector2d::Zero();
};

class VioPipeline {
 public:
  VioPipeline(const EstimatorOptions& options, const vision::TrackerOptions& tracker_options,
              const vision::CameraModel& cam0, const vision::CameraModel& cam1);
  /// No cameras: only addBlindFrame may clock the estimator (options.use_vision = false).
  explicit VioPipeline(const EstimatorOptions& options);

  void setFrameCallback(std::function<void(const PipelineFrame&)> callback);
  void setImuRateCallback(std::function<void(const EstimatorState&)> callback);

  void setLegKinematics(std::shared_ptr<const legs::LegKinematics> kinematics) {
    estimator_.setLegKinematics(std::move(kinematics));
  }
  void addImu(const ImuSample& sample) { estimator_.addImu(sample); }
  void addJoints(const JointState& joints) { estimator_.addJoints(joints); }
  void addContact(const ContactState& contact) { estimator_.addContact(contact); }
  /// A stereo pair (right may be empty: left-only frame; left empty: a missing image, reported).
  void addStereo(TimeNs t_ns, const cv::Mat& left, const cv::Mat& right);
  /// A window frame without image features at t_ns (leg-inertial clock, or a camera blackout).
  void addBlindFrame(TimeNs t_ns);
  void flush() { estimator_.flush(); }

  const Estimator& estimator() const { return estimator_; }

 private:
  std::unique_ptr<vision::FeatureTracker> tracker_;  ///< null without cameras
  Estimator estimator_;
  void connect();
  std::function<void(const PipelineFrame&)> callback_;
  std::deque<PipelineFrame> pending_;  ///< tracked frames waiting for the estimator
};

}  // namespace walkvio::estimator
