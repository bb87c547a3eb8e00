#pragma once
// Images and IMU in, body states out: the front end (FeatureTracker) feeding the Estimator, with
// per-frame timings for the stats output. Feed measurements in time order.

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

  void setFrameCallback(std::function<void(const PipelineFrame&)> callback);
  void setImuRateCallback(std::function<void(const EstimatorState&)> callback);

  void addImu(const ImuSample& sample) { estimator_.addImu(sample); }
  /// A stereo pair (right may be empty: left-only frame; left empty: a missing image, reported).
  void addStereo(TimeNs t_ns, const cv::Mat& left, const cv::Mat& right);
  void flush() { estimator_.flush(); }

  const Estimator& estimator() const { return estimator_; }

 private:
  vision::FeatureTracker tracker_;
  Estimator estimator_;
  std::function<void(const PipelineFrame&)> callback_;
  std::deque<PipelineFrame> pending_;  ///< tracked frames waiting for the estimator
};

}  // namespace walkvio::estimator
