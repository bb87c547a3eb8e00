// The Estimator's orchestration: the input buffers, the per-frame sequence (new slot,
// initialization or solve, failure check, outliers, marginalization, IMU-rate output) and the
// reset. Each step lives in its own file (see estimator.hpp).
#include "walkvio/estimator/estimator.hpp"

#include <ceres/ceres.h>

#include <memory>
#include <optional>

#include "walkvio/core/log.hpp"
#include "walkvio/core/stopwatch.hpp"
#include "walkvio/core/time.hpp"
#include "walkvio/estimator/frame_prediction.hpp"
#include "walkvio/estimator/reprojection_terms.hpp"
#include "walkvio/estimator/window_initialization.hpp"
#include "walkvio/estimator/window_marginalization.hpp"
#include "walkvio/estimator/window_problem.hpp"

namespace walkvio::estimator {

std::string toString(EstimatorStatus status) {
  switch (status) {
    case EstimatorStatus::kInitializing:
      return "initializing";
    case EstimatorStatus::kTracking:
      return "tracking";
    case EstimatorStatus::kReset:
      return "reset";
    case EstimatorStatus::kLegInertial:
      return "leg_inertial";
  }
  return "unknown";
}

namespace {

imu::ImuNoise inflated(const imu::ImuNoise& noise, double accel_inflation, double gyro_inflation) {
  imu::ImuNoise out = noise;
  out.accel_noise_density *= accel_inflation;
  out.accel_random_walk *= accel_inflation;
  out.gyro_noise_density *= gyro_inflation;
  out.gyro_random_walk *= gyro_inflation;
  return out;
}

}  // namespace

Estimator::Estimator(const EstimatorOptions& options)
    : options_(options),
      window_(options.window_size),
      legs_(options),
      failure_(options.failure, options.use_vision),
      reprojection_loss_(std::make_unique<ceres::HuberLoss>(options.solver.reprojection_huber_px)),
      preintegration_noise_(inflated(options.imu_noise, options.accel_noise_inflation,
                                     options.gyro_noise_inflation)) {
  poseToParameters(options_.T_body_cam0, window_.frames.T_body_cam[0].data());
  poseToParameters(options_.T_body_cam1, window_.frames.T_body_cam[1].data());
  window_.frames.td[0] = options_.td_s;
  legs_.updateWeight(window_);
}

Estimator::~Estimator() = default;

void Estimator::setFrameCallback(std::function<void(const FrameResult&)> callback) {
  frame_callback_ = std::move(callback);
}

void Estimator::setImuRateCallback(std::function<void(const EstimatorState&)> callback) {
  imu_rate_callback_ = std::move(callback);
}

void Estimator::setLegKinematics(std::shared_ptr<const legs::LegKinematics> kinematics) {
  legs_.setKinematics(std::move(kinematics));
}

void Estimator::addImu(const ImuSample& sample) {
  if (!sample.gyro_rad_s.allFinite() || !sample.accel_m_s2.allFinite()) {
    log::warn("IMU sample at {} ns is not finite: dropped", sample.t_ns);
    return;
  }
  if (!imu_.empty() && sample.t_ns <= imu_.back().t_ns) {
    log::warn("IMU sample at {} ns is not after the previous one ({} ns): dropped", sample.t_ns,
              imu_.back().t_ns);
    return;
  }
  // The same gap rule as the preintegration's, which inflates the interval's noise.
  if (!imu_.empty() &&
      sample.t_ns - imu_.back().t_ns > secondsToNs(options_.imu_noise.max_sample_gap_s)) {
    log::warn("IMU gap of {:.3f} s before {} ns: interpolating across it",
              nsToSeconds(sample.t_ns - imu_.back().t_ns), sample.t_ns);
  }
  imu_.push_back(sample);
  processQueuedFrames();
  updatePropagation();
}

void Estimator::addFrame(const vision::FrameFeatures& frame) {
  if (frame.status == vision::FrameStatus::kOk) {
    if (unusable_images_ > 0) {
      log::warn("frame at {} ns: images usable again after {} refused frame(s) ({:.2f} s)",
                frame.t_ns, unusable_images_, nsToSeconds(frame.t_ns - *unusable_since_));
      unusable_images_ = 0;
    }
    frame_queue_.push_back(frame);
  } else if (frame.status == vision::FrameStatus::kStampNotIncreasing || !options_.use_imu) {
    reportNotProcessed(frame.t_ns, "skipped: " + vision::toString(frame.status));
    return;
  } else {
    // A refused image (missing, frozen, wrong size) still clocks the window: a frame without
    // features, carried by the IMU (and the legs), so a blackout leaves no hole in the window.
    if (unusable_images_++ == 0) {
      unusable_since_ = frame.t_ns;
      log::warn("frame at {} ns: image not usable ({}); frames go on without features", frame.t_ns,
                vision::toString(frame.status));
    }
    frame_queue_.push_back(vision::FrameFeatures::blind(frame.t_ns));
  }
  processQueuedFrames();
}

void Estimator::addJoints(const JointState& joints) {
  if (legs_.addJoints(joints)) processQueuedFrames();
}

void Estimator::addContact(const ContactState& contact) {
  if (legs_.addContact(contact)) processQueuedFrames();
}

void Estimator::flush() {
  processQueuedFrames();
  for (const auto& frame : frame_queue_) reportDropped(frame, "no IMU data after it");
  frame_queue_.clear();
}

std::vector<EstimatorState> Estimator::windowStates() const { return window_.states(); }

void Estimator::reportDropped(const vision::FrameFeatures& frame, const std::string& why) {
  reportNotProcessed(frame.t_ns, "dropped: " + why);
}

void Estimator::reportNotProcessed(TimeNs t_ns, const std::string& what) {
  log::warn("frame at {} ns {}", t_ns, what);
  FrameResult result;
  result.t_ns = t_ns;
  result.status = initialized_ ? EstimatorStatus::kTracking : EstimatorStatus::kInitializing;
  result.message = "frame " + what;
  if (frame_callback_) frame_callback_(result);
}

void Estimator::processQueuedFrames() {
  while (!frame_queue_.empty() && !imu_.empty()) {
    const TimeNs t_img = frame_queue_.front().t_ns + secondsToNs(window_.frames.td[0]);
    if (imu_.back().t_ns < t_img || legs_.waitingForData(t_img, imu_.back().t_ns)) return;
    const vision::FrameFeatures frame = std::move(frame_queue_.front());
    frame_queue_.pop_front();
    if (!window_.empty() && t_img <= window_.t(window_.newest)) {
      reportDropped(frame, "not after the previous frame");
      continue;
    }
    if (imu_.front().t_ns > t_img) {
      reportDropped(frame, "no IMU data before it");
      continue;
    }
    const Stopwatch estimator_time;
    FrameResult result = processFrame(frame, t_img);
    result.estimator_ms = estimator_time.elapsedMs();
    if (frame_callback_) frame_callback_(result);
  }
}

FrameResult Estimator::processFrame(const vision::FrameFeatures& frame, TimeNs t_img) {
  FrameResult result;
  result.t_ns = t_img;
  result.num_features = static_cast<int>(frame.features.size());
  if (!addWindowFrame(frame, t_img, result)) return result;
  if (!initialized_ && !options_.use_vision) return startWithoutVision(result);
  if (!initialized_) return initializationStep(frame, t_img, result);
  return trackingStep(result);
}

bool Estimator::addWindowFrame(const vision::FrameFeatures& frame, TimeNs t_img,
                               FrameResult& result) {
  if (window_.empty()) {
    initializeFirstFrame(t_img);
  } else if (!predictNextFrame(imu_, window_, t_img, preintegration_noise_,
                               options_.gravity_m_s2)) {
    result.message = "IMU does not cover the frame";
    return false;
  } else {
    ++window_.newest;
  }
  const int slot = window_.newest;
  window_.feet(slot) = legs_.footFrameAt(
      t_img, slot > 0 ? std::optional<TimeNs>(window_.t(slot - 1)) : std::nullopt);
  window_.frames.mean_pixel_motion[static_cast<std::size_t>(slot)] = frame.mean_pixel_motion;
  legs_.prune(window_.t(slot));
  result.keyframe =
      !options_.use_vision ||
      features_.addFrame(slot, frame, window_.frames.td[0], options_.focal_length_px,
                         options_.keyframe.min_parallax_px, options_.keyframe.min_tracked,
                         options_.keyframe.min_long_tracks);
  return true;
}

FrameResult Estimator::startWithoutVision(FrameResult& result) {
  // IMU and legs only: the first frame is gravity-aligned (initializeFirstFrame), at rest or
  // not; the leg factors make the velocity observable from the next frame on.
  initialized_ = true;
  failure_.clearRestart();
  window_.prior.bias_accel = window_.frames.nav(0).accel_bias;
  window_.prior.bias_gyro = window_.frames.nav(0).gyro_bias;
  result.status = EstimatorStatus::kTracking;
  result.state = window_.stateOf(window_.newest);
  updatePropagation();
  return result;
}

FrameResult Estimator::initializationStep(const vision::FrameFeatures& frame, TimeNs t_img,
                                          FrameResult& result) {
  const int W = options_.window_size;
  result.status = EstimatorStatus::kInitializing;
  if (window_.newest > 0 && !alignNewestByPnP(window_, features_, options_.focal_length_px)) {
    // Not enough triangulated structure yet: restart the window from this frame.
    log::debug("PnP failed at {} ns: restarting initialization", t_img);
    restartInitialization(frame, t_img);
  }
  if (window_.newest == W && !plausibleSpecificForce(window_, options_)) {
    restartInitialization(frame, t_img);
  }
  features_.triangulate(window_.cameraPoses(), options_.max_depth_m);
  if (window_.newest != W) return result;
  finishInitialization(window_);
  initialized_ = true;
  failure_.clearRestart();
  if (!optimize(result)) {
    resetWindow("optimization failed at initialization");
    result.status = EstimatorStatus::kReset;
    return result;
  }
  result.status = EstimatorStatus::kTracking;
  result.state = window_.stateOf(window_.newest);
  const Stopwatch marginalization_time;
  marginalizeAndSlide(true);
  result.marginalization_ms = marginalization_time.elapsedMs();
  updatePropagation();
  return result;
}

FrameResult Estimator::trackingStep(FrameResult& result) {
  result.status = EstimatorStatus::kTracking;
  const EstimatorState previous = window_.stateOf(window_.newest - 1);
  features_.triangulate(window_.cameraPoses(), options_.max_depth_m);
  const bool solved = optimize(result);
  const auto failure = solved ? failure_.detect(window_, features_, previous, legs_.available())
                              : std::optional<std::string>("solver failed");
  if (failure) {
    result.status = EstimatorStatus::kReset;
    result.message = *failure;
    failure_.chooseRestart(previous);
    resetWindow(*failure);
    return result;
  }
  if (failure_.visionLost()) result.status = EstimatorStatus::kLegInertial;
  rejectOutliers(features_, window_, options_.min_observations, options_.focal_length_px,
                 options_.outlier_reprojection_px);
  result.state = window_.stateOf(window_.newest);
  failure_.remember(*result.state);
  const Stopwatch marginalization_time;
  marginalizeAndSlide(result.keyframe);
  result.marginalization_ms = marginalization_time.elapsedMs();
  features_.removeFailures();
  updatePropagation();
  return result;
}

void Estimator::initializeFirstFrame(TimeNs t_img) {
  window_.startAt(t_img, firstFrameState(imu_, t_img, failure_.restartFrom()));
  while (imu_.size() > 1 && imu_[1].t_ns <= t_img) imu_.pop_front();
}

void Estimator::restartInitialization(const vision::FrameFeatures& frame, TimeNs t_img) {
  features_.clear();
  restartAtNewest(window_, t_img);
  features_.addFrame(0, frame, window_.frames.td[0], options_.focal_length_px, 0.0, 0, 0);
}

bool Estimator::optimize(FrameResult& result) {
  const Stopwatch build_time;
  repropagateWindow(window_, options_);
  WindowProblem problem(window_, options_, &pose_manifold_);
  problem.registerBlocks();
  problem.addPrior();
  problem.addImuTerms();
  result.num_window_features = problem.addReprojectionTerms(features_, reprojection_loss_.get());
  legs_.updateWeight(window_);
  result.gamma = legs_.adaptiveWeight().gamma;
  result.gamma_eigenvalues = legs_.adaptiveWeight().lambda_scaled;
  problem.addLegTerms(legs_);
  result.build_ms = build_time.elapsedMs();

  const NavState oldest_before = window_.frames.nav(0);
  const Stopwatch solve_time;
  SolveCounts counts;
  const bool usable = problem.solve(legs_, counts);
  window_.holdGauge(oldest_before);
  result.solver_ms = solve_time.elapsedMs();
  problem.countLegTerms(counts);
  result.solver_iterations += counts.iterations;
  result.solver_tried_steps += counts.tried_steps;
  result.solver_accepted_steps += counts.accepted_steps;
  result.leg_factors_gated += counts.leg_factors_gated;
  result.leg_factors += counts.leg_factors;
  result.leg_cost += counts.leg_cost;
  problem.writeBackLandmarks(features_);
  return usable;
}

void Estimator::marginalizeAndSlide(bool keyframe) {
  walkvio::estimator::marginalizeAndSlide(keyframe, initialized_, window_, features_,
                                          {options_, legs_, reprojection_loss_.get()});
}

void Estimator::resetWindow(const std::string& reason) {
  ++reset_count_;
  log::warn("estimator reset #{}: {}; re-initializing", reset_count_, reason);
  features_.clear();
  window_.clear();
  initialized_ = false;
  failure_.reset();
  propagation_.reset();
}

void Estimator::updatePropagation() {
  if (!initialized_ || window_.empty()) return;
  propagation_.update(window_, imu_, options_.gravity_m_s2, imu_rate_callback_);
}

}  // namespace walkvio::estimator
