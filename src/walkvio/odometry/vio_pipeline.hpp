#pragma once
// Images, IMU and legs in, body states out: the front end (FeatureTracker) feeding the Estimator,
// with per-frame timings for the stats output. Feed measurements in time order. Without cameras
// (leg-inertial) the estimator is clocked by addBlindFrame.
//
// Threaded mode (PipelineOptions::threaded): addStereo tracks the features in the caller's thread
// and hands the frame to a worker thread that runs the Estimator (its window optimization and
// marginalization). IMU, joint and contact samples and blind frames travel through
// the same FIFO queue, so the estimator sees exactly the call sequence of single-thread mode and
// the results are identical whenever the solver is iteration-bound (not cut by its time budget).
// The queue holds at most queue_capacity frames; a caller that gets that far ahead blocks until
// the worker catches up, so no measurement is ever dropped. In threaded mode:
//  - the frame and IMU-rate callbacks run in the worker thread (one at a time, in order);
//    setting them (or the leg kinematics) first waits until the queue is drained;
//  - estimator() may be read only after flush() (or from inside a callback);
//  - flush() waits until everything queued is processed, then flushes the estimator and joins the
//    worker; measurements added afterwards start a new worker;
//  - the destructor does not flush: it discards what is still queued, lets the worker finish the
//    call it is in and joins it;
//  - an exception thrown in the worker (e.g. by a callback) stops the processing and is rethrown
//    by the next add / flush call in the caller's thread.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <thread>
#include <variant>

#include "walkvio/estimator/estimator.hpp"
#include "walkvio/odometry/pipeline_options.hpp"
#include "walkvio/vision/feature_tracker.hpp"

namespace walkvio::odometry {

/// One processed frame with its timings.
struct PipelineFrame {
  estimator::FrameResult result;
  double frontend_ms = 0.0;
  double total_ms = 0.0;  ///< front end + estimator (FrameResult::estimator_ms) for this frame
  int num_tracked = 0;    ///< features tracked from the previous frame
  int num_stereo = 0;
  Eigen::Vector2d mean_pixel_motion = Eigen::Vector2d::Zero();
};

class VioPipeline {
 public:
  VioPipeline(const estimator::EstimatorOptions& options, const vision::TrackerOptions& tracker_options,
              const vision::CameraModel& cam0, const vision::CameraModel& cam1,
              const PipelineOptions& pipeline_options = {});
  /// No cameras: only addBlindFrame may clock the estimator (options.use_vision = false).
  explicit VioPipeline(const estimator::EstimatorOptions& options,
                       const PipelineOptions& pipeline_options = {});
  ~VioPipeline();
  VioPipeline(const VioPipeline&) = delete;
  VioPipeline& operator=(const VioPipeline&) = delete;

  void setFrameCallback(std::function<void(const PipelineFrame&)> callback);
  void setImuRateCallback(std::function<void(const estimator::EstimatorState&)> callback);

  void setLegKinematics(std::shared_ptr<const legs::LegKinematics> kinematics);
  void addImu(const ImuSample& sample);
  void addJoints(const JointState& joints);
  void addContact(const ContactState& contact);
  /// A stereo pair (right may be empty: left-only frame; left empty: a missing image, reported).
  void addStereo(TimeNs t_ns, const cv::Mat& left, const cv::Mat& right);
  /// A window frame without image features at t_ns (leg-inertial clock, or a camera blackout).
  void addBlindFrame(TimeNs t_ns);
  /// Processes everything fed so far (threaded: drains the queue and joins the worker).
  void flush();

  const estimator::Estimator& estimator() const { return estimator_; }
  const PipelineOptions& pipelineOptions() const { return pipeline_options_; }

 private:
  /// A tracked (or blind) frame with its front-end statistics.
  struct FrameJob {
    vision::FrameFeatures features;
    PipelineFrame stats;
  };
  struct FlushJob {};
  using Event = std::variant<ImuSample, JointState, ContactState, FrameJob, FlushJob>;

  void connect();
  /// Hands an event to the estimator: directly, or through the worker's queue.
  void submit(Event event);
  /// Runs one event on the estimator (the caller's thread, or the worker's).
  void apply(Event& event);
  void workerLoop();
  /// Joins the worker: after processing the queue, or at once dropping it (discard).
  void stopWorker(bool discard);
  /// Rethrows (once) an exception the worker stopped on.
  void rethrowWorkerError();

  PipelineOptions pipeline_options_;
  std::unique_ptr<vision::FeatureTracker> tracker_;  ///< null without cameras
  estimator::Estimator estimator_;
  std::function<void(const PipelineFrame&)> callback_;
  std::deque<PipelineFrame> pending_;  ///< frames given to the estimator, waiting for a result

  // Threaded mode. The queue, the flags and the error are guarded by mutex_.
  std::mutex mutex_;
  std::condition_variable work_available_;   ///< worker waits: an event or stop_
  std::condition_variable space_available_;  ///< caller waits: a frame slot or an error
  std::deque<Event> queue_;
  std::size_t queued_frames_ = 0;
  bool stop_ = false;     ///< worker: exit once the queue is empty (or at once with discard_)
  bool discard_ = false;  ///< worker: drop what is queued
  std::exception_ptr worker_error_;
  std::thread worker_;
};

}  // namespace walkvio::odometry
