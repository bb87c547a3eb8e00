#pragma once
// The sliding-window stereo-inertial estimator (the paper's VINS-Fusion baseline with the leg
// kinematic factor and its weight). Orchestration only: the window's slots, landmarks and prior
// in SlidingWindow (sliding_window.hpp), the frame prediction from the IMU in
// frame_prediction.hpp, initialization in window_initialization.hpp, one solve in WindowProblem
// (window_problem.hpp), the leg data and terms in LegTerms (leg_terms.hpp), failures in
// FailureMonitor (failure_handling.hpp), marginalization in window_marginalization.hpp and the
// IMU-rate output in ImuRatePropagator (imu_propagation.hpp); the math lives in factors/.
//
// Feed IMU samples and tracked frames in time order. A frame is processed once the IMU covers
// its stamp (+ td); results arrive through the callback given to setFrameCallback, in order.
// The estimator never throws on bad data: NaN or out-of-order samples are dropped with a warning;
// a frame whose image was refused still clocks the window, without features. Lost vision with
// leg factors continues on IMU and legs (status kLegInertial) until features return; any other
// failure (non-finite state, biases, speed, a jump, lost vision without legs) resets the window
// and re-initializes from the state restart_lookback_s before it (FailureOptions).

#include <ceres/loss_function.h>

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "walkvio/core/types.hpp"
#include "walkvio/estimator/estimator_options.hpp"
#include "walkvio/estimator/estimator_state.hpp"
#include "walkvio/estimator/failure_handling.hpp"
#include "walkvio/estimator/factors/leg_factor.hpp"
#include "walkvio/estimator/factors/marginalization.hpp"
#include "walkvio/estimator/feature_manager.hpp"
#include "walkvio/estimator/imu_propagation.hpp"
#include "walkvio/estimator/leg_terms.hpp"
#include "walkvio/estimator/sliding_window.hpp"
#include "walkvio/estimator/window_state.hpp"
#include "walkvio/legs/joint_smoothing.hpp"
#include "walkvio/legs/leg_kinematics.hpp"
#include "walkvio/vision/frame_features.hpp"

namespace walkvio::estimator {

/// kLegInertial: initialized, vision lost (no usable features for FailureOptions::lost_frames
/// frames), tracking on IMU and legs until features return.
enum class EstimatorStatus { kInitializing, kTracking, kReset, kLegInertial };
std::string toString(EstimatorStatus status);

/// What happened with one frame.
struct FrameResult {
  TimeNs t_ns = 0;
  EstimatorStatus status = EstimatorStatus::kInitializing;
  bool keyframe = false;
  std::optional<EstimatorState> state;  ///< body state at the frame (once initialized)
  double build_ms = 0.0;                ///< factor construction before the solve
  double solver_ms = 0.0;
  double marginalization_ms = 0.0;
  double estimator_ms = 0.0;  ///< the whole frame in the estimator: the three above and
                              ///< the bookkeeping (triangulation, outliers, propagation)
  int solver_iterations = 0;
  /// Solver steps that were tried (iterations after the first) and accepted: a solve that tried
  /// steps and accepted none left the window where the prediction put it.
  int solver_tried_steps = 0;
  int solver_accepted_steps = 0;
  int num_features = 0;         ///< features of this frame
  int num_window_features = 0;  ///< features in the optimization
  int leg_factors = 0;          ///< leg factors in the optimization
  int leg_factors_gated = 0;    ///< leg factors dropped by the chi-square gate (slip)
  double leg_cost = 0.0;        ///< leg factors' share of the final cost (after the robust loss)
  /// Walking-motion weight of this window (walk-vio; identity otherwise) and its eigenvalues
  /// Lambda / lambda_ref after clamping (body axes, see adaptive_weight.hpp).
  Eigen::Matrix3d gamma = Eigen::Matrix3d::Identity();
  Eigen::Vector3d gamma_eigenvalues = Eigen::Vector3d::Ones();
  std::string message;  ///< reason of a reset, etc.
};

class Estimator {
 public:
  explicit Estimator(const EstimatorOptions& options);
  ~Estimator();
  Estimator(const Estimator&) = delete;
  Estimator& operator=(const Estimator&) = delete;

  void setFrameCallback(std::function<void(const FrameResult&)> callback);
  /// Called for every IMU sample once initialized, with the state propagated from the newest
  /// optimized frame (IMU-rate output).
  void setImuRateCallback(std::function<void(const EstimatorState&)> callback);

  /// Leg kinematics for the leg factors (options.legs.enabled); without it no leg factor is made.
  void setLegKinematics(std::shared_ptr<const legs::LegKinematics> kinematics);

  void addImu(const ImuSample& sample);
  void addFrame(const vision::FrameFeatures& frame);
  /// Joint encoder readings in the kinematics' joint order; non-finite, mis-sized or
  /// out-of-order samples are dropped with a warning.
  void addJoints(const JointState& joints);
  /// Contact states (flags, or detected from forces upstream).
  void addContact(const ContactState& contact);
  /// Processes the frames still queued that the IMU covers; drops the others with a warning.
  void flush();

  bool initialized() const { return initialized_; }
  /// States of every frame in the window, oldest first (diagnostics).
  std::vector<EstimatorState> windowStates() const;
  int resetCount() const { return reset_count_; }
  /// Current camera-IMU time offset td [s] (estimated with options.estimate_td).
  double timeOffsetS() const { return window_.frames.td[0]; }
  /// Current T_body_cam of camera 0 or 1 (estimated with options.estimate_extrinsics).
  Se3 T_body_cam(int camera) const { return window_.frames.T_body_cam_of(camera); }
  const EstimatorOptions& options() const { return options_; }

 private:
  void processQueuedFrames();
  void reportDropped(const vision::FrameFeatures& frame, const std::string& why);
  /// Logs "frame at <t> ns <what>" and hands the frame's result (no state) to the callback.
  void reportNotProcessed(TimeNs t_ns, const std::string& what);
  FrameResult processFrame(const vision::FrameFeatures& frame, TimeNs t_img);
  /// Puts the frame into a new window slot (predicted from the IMU), with its feet and features;
  /// false (result.message set) when the IMU does not cover it.
  bool addWindowFrame(const vision::FrameFeatures& frame, TimeNs t_img, FrameResult& result);
  /// Without cameras: the first frame starts tracking at once.
  FrameResult startWithoutVision(FrameResult& result);
  /// Grows the initialization window; initializes once it is full.
  FrameResult initializationStep(const vision::FrameFeatures& frame, TimeNs t_img,
                                 FrameResult& result);
  /// Solve, failure check, outliers, marginalization of an initialized window.
  FrameResult trackingStep(FrameResult& result);
  void initializeFirstFrame(TimeNs t_img);
  /// Starts the initialization window anew at this frame (slot 0).
  void restartInitialization(const vision::FrameFeatures& frame, TimeNs t_img);
  /// One solve of the window (window_problem.hpp); false when the start was not usable.
  bool optimize(FrameResult& result);
  void marginalizeAndSlide(bool keyframe);
  void resetWindow(const std::string& reason);
  void updatePropagation();

  EstimatorOptions options_;
  std::function<void(const FrameResult&)> frame_callback_;
  std::function<void(const EstimatorState&)> imu_rate_callback_;

  std::deque<ImuSample> imu_;  ///< samples not yet older than the newest frame
  std::deque<vision::FrameFeatures> frame_queue_;
  SlidingWindow window_;
  FeatureManager features_;
  LegTerms legs_;
  FailureMonitor failure_;
  ImuRatePropagator propagation_;
  bool initialized_ = false;
  int reset_count_ = 0;
  int unusable_images_ = 0;  ///< consecutive frames whose image was refused
  std::optional<TimeNs> unusable_since_;

  std::unique_ptr<ceres::LossFunction> reprojection_loss_;
  imu::ImuNoise preintegration_noise_;  ///< options_.imu_noise, inflated
  PoseManifold pose_manifold_;
};

}  // namespace walkvio::estimator
