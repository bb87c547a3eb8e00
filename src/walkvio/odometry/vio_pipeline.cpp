#include "walkvio/odometry/vio_pipeline.hpp"

#include <algorithm>
#include <utility>

#include "walkvio/core/stopwatch.hpp"

namespace walkvio::odometry {

VioPipeline::VioPipeline(const estimator::EstimatorOptions& options,
                         const vision::TrackerOptions& tracker_options,
                         const vision::CameraModel& cam0, const vision::CameraModel& cam1,
                         const PipelineOptions& pipeline_options)
    : pipeline_options_(pipeline_options),
      tracker_(std::make_unique<vision::FeatureTracker>(
          tracker_options, cam0, cam1, options.T_body_cam0.inverse() * options.T_body_cam1)),
      estimator_(options) {
  connect();
}

VioPipeline::VioPipeline(const estimator::EstimatorOptions& options, const PipelineOptions& pipeline_options)
    : pipeline_options_(pipeline_options), estimator_(options) {
  connect();
}

VioPipeline::~VioPipeline() { stopWorker(true); }

void VioPipeline::connect() {
  estimator_.setFrameCallback([this](const estimator::FrameResult& result) {
    // Frames reach the estimator in order; match the result to the oldest pending frame.
    PipelineFrame frame;
    if (!pending_.empty()) {
      frame = std::move(pending_.front());
      pending_.pop_front();
    }
    frame.result = result;
    frame.total_ms = frame.frontend_ms + result.estimator_ms;
    if (callback_) callback_(frame);
  });
}

void VioPipeline::setFrameCallback(std::function<void(const PipelineFrame&)> callback) {
  stopWorker(false);
  callback_ = std::move(callback);
}

void VioPipeline::setImuRateCallback(std::function<void(const estimator::EstimatorState&)> callback) {
  stopWorker(false);
  estimator_.setImuRateCallback(std::move(callback));
}

void VioPipeline::setLegKinematics(std::shared_ptr<const legs::LegKinematics> kinematics) {
  stopWorker(false);
  estimator_.setLegKinematics(std::move(kinematics));
}

void VioPipeline::addImu(const ImuSample& sample) { submit(sample); }
void VioPipeline::addJoints(const JointState& joints) { submit(joints); }
void VioPipeline::addContact(const ContactState& contact) { submit(contact); }

void VioPipeline::addStereo(TimeNs t_ns, const cv::Mat& left, const cv::Mat& right) {
  if (!tracker_) {
    addBlindFrame(t_ns);
    return;
  }
  rethrowWorkerError();  // before tracking: the frame would be lost otherwise
  const Stopwatch frontend_time;
  FrameJob job;
  job.features = tracker_->track(t_ns, left, right);
  job.stats.frontend_ms = frontend_time.elapsedMs();
  job.stats.num_tracked = job.features.stats.num_tracked;
  job.stats.num_stereo = job.features.stats.num_stereo;
  job.stats.mean_pixel_motion = job.features.mean_pixel_motion;
  submit(std::move(job));
}

void VioPipeline::addBlindFrame(TimeNs t_ns) {
  FrameJob job;
  job.features = vision::FrameFeatures::blind(t_ns);
  submit(std::move(job));
}

void VioPipeline::flush() {
  submit(FlushJob{});
  stopWorker(false);
  rethrowWorkerError();
}

void VioPipeline::apply(Event& event) {
  if (auto* imu = std::get_if<ImuSample>(&event)) {
    estimator_.addImu(*imu);
  } else if (auto* joints = std::get_if<JointState>(&event)) {
    estimator_.addJoints(*joints);
  } else if (auto* contact = std::get_if<ContactState>(&event)) {
    estimator_.addContact(*contact);
  } else if (auto* frame = std::get_if<FrameJob>(&event)) {
    pending_.push_back(std::move(frame->stats));
    estimator_.addFrame(frame->features);
  } else {
    estimator_.flush();
  }
}

void VioPipeline::submit(Event event) {
  if (!pipeline_options_.threaded) {
    apply(event);
    return;
  }
  rethrowWorkerError();
  const bool is_frame = std::holds_alternative<FrameJob>(event);
  const std::size_t capacity = std::max<std::size_t>(1, pipeline_options_.queue_capacity);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!worker_.joinable()) worker_ = std::thread([this] { workerLoop(); });
    space_available_.wait(lock, [&] {
      return !is_frame || queued_frames_ < capacity || worker_error_ != nullptr;
    });
    if (worker_error_ == nullptr) {
      queue_.push_back(std::move(event));
      if (is_frame) ++queued_frames_;
    }
  }
  work_available_.notify_one();
  rethrowWorkerError();
}

void VioPipeline::workerLoop() {
  for (;;) {
    Event event;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      work_available_.wait(lock, [this] { return !queue_.empty() || stop_; });
      if (queue_.empty() || discard_) return;
      event = std::move(queue_.front());
      queue_.pop_front();
      if (std::holds_alternative<FrameJob>(event)) --queued_frames_;
    }
    space_available_.notify_one();
    try {
      apply(event);
    } catch (...) {
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        worker_error_ = std::current_exception();
        queue_.clear();
        queued_frames_ = 0;
      }
      space_available_.notify_all();
      return;
    }
  }
}

void VioPipeline::stopWorker(bool discard) {
  if (!worker_.joinable()) return;  // only the caller's thread starts and joins the worker
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    if (discard) {
      discard_ = true;
      queue_.clear();
      queued_frames_ = 0;
    }
  }
  work_available_.notify_all();
  worker_.join();
  const std::lock_guard<std::mutex> lock(mutex_);
  stop_ = false;
  discard_ = false;
}

void VioPipeline::rethrowWorkerError() {
  std::exception_ptr error;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::swap(error, worker_error_);
  }
  if (error == nullptr) return;
  if (worker_.joinable()) worker_.join();  // it has returned after storing the error
  std::rethrow_exception(error);
}

}  // namespace walkvio::odometry
