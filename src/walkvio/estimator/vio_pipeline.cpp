#include "walkvio/estimator/vio_pipeline.hpp"

#include "walkvio/core/stopwatch.hpp"

#include <limits>

namespace walkvio::estimator {

VioPipeline::VioPipeline(const EstimatorOptions& options,
                         const vision::TrackerOptions& tracker_options,
                         const vision::CameraModel& cam0, const vision::CameraModel& cam1)
    : tracker_(std::make_unique<vision::FeatureTracker>(
          tracker_options, cam0, cam1, options.T_body_cam0.inverse() * options.T_body_cam1)),
      estimator_(options) {
  connect();
}

VioPipeline::VioPipeline(const EstimatorOptions& options) : estimator_(options) { connect(); }

void VioPipeline::connect() {
  estimator_.setFrameCallback([this](const FrameResult& result) {
    // Frames reach the estimator in order; match the result to the oldest pending frame.
    PipelineFrame frame;
    if (!pending_.empty()) {
      frame = pending_.front();
      pending_.pop_front();
    }
    frame.result = result;
    frame.total_ms = frame.frontend_ms + result.solver_ms;
    if (callback_) callback_(frame);
  });
}

void VioPipeline::setFrameCallback(std::function<void(const PipelineFrame&)> callback) {
  callback_ = std::move(callback);
}

void VioPipeline::setImuRateCallback(std::function<void(const EstimatorState&)> callback) {
  estimator_.setImuRateCallback(std::move(callback));
}

void VioPipeline::addStereo(TimeNs t_ns, const cv::Mat& left, const cv::Mat& right) {
  const Stopwatch frontend_time;
  if (!tracker_) {
    addBlindFrame(t_ns);
    return;
  }
  const vision::FrameFeatures features = tracker_->track(t_ns, left, right);
  PipelineFrame frame;
  frame.frontend_ms = frontend_time.elapsedMs();
  frame.num_tracked = features.stats.num_tracked;
  frame.num_stereo = features.stats.num_stereo;
  frame.mean_pixel_motion = features.mean_pixel_motion;
  pending_.push_back(frame);
  estimator_.addFrame(features);
}

void VioPipeline::addBlindFrame(TimeNs t_ns) {
  vision::FrameFeatures features;
  features.t_ns = t_ns;
  features.mean_pixel_motion = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  pending_.push_back(PipelineFrame{});
  estimator_.addFrame(features);
}

}  // namespace walkvio::estimator
