#pragma once
// The sliding-window stereo-inertial estimator (design 2.1; the paper's VINS-Fusion baseline).
// Orchestration only: the math lives in factors/, the window bookkeeping in FeatureManager and
// WindowState, initialization in initialization.hpp.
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
#include "walkvio/estimator/factors/leg_factor.hpp"
#include "walkvio/estimator/factors/marginalization.hpp"
#include "walkvio/estimator/feature_manager.hpp"
#include "walkvio/estimator/window_state.hpp"
#include "walkvio/legs/joint_smoothing.hpp"
#include "walkvio/legs/leg_kinematics.hpp"
#include "walkvio/vision/frame_features.hpp"

namespace walkvio::estimator {

struct EstimatorState {
  TimeNs t_ns = 0;
  Se3 T_world_body;
  Eigen::Vector3d v_world_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
};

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
  double timeOffsetS() const { return window_.td[0]; }
  /// Current T_body_cam of camera 0 or 1 (estimated with options.estimate_extrinsics).
  Se3 T_body_cam(int camera) const { return window_.T_body_cam_of(camera); }
  const EstimatorOptions& options() const { return options_; }

 private:
  void processQueuedFrames();
  void reportDropped(const vision::FrameFeatures& frame, const std::string& why);
  /// Logs "frame at <t> ns <what>" and hands the frame's result (no state) to the callback.
  void reportNotProcessed(TimeNs t_ns, const std::string& what);
  FrameResult processFrame(const vision::FrameFeatures& frame, TimeNs t_img);
  /// Integrates the IMU from the newest slot's stamp to t_img into slot `newest_ + (slot copy)`.
  bool integrateTo(TimeNs t_img);
  void initializeFirstFrame(TimeNs t_img);
  bool initializeWithPnP();
  void finishInitialization();
  /// Starts the initialization window anew at this frame (slot 0).
  void restartInitialization(const vision::FrameFeatures& frame, TimeNs t_img);
  /// The window's mean specific force is within max_init_accel_deviation of g (no IMU glitch).
  bool plausibleSpecificForce() const;
  bool optimize(FrameResult& result);
  void marginalizeAndSlide(bool keyframe);
  /// A Marginalizer that knows the window's pose blocks and its constant blocks.
  Marginalizer windowMarginalizer() const;
  void marginalizeOldest();
  void marginalizeSecondNewest();
  void slideOldest();
  void slideSecondNewest();
  std::optional<std::string> detectFailure(const EstimatorState& previous);
  void resetWindow(const std::string& reason);
  /// Keeps the output states of the last restart_lookback_s + 1 s for restartState.
  void rememberState(const EstimatorState& state);
  /// Where to restart after a failure caught at `previous` (FailureOptions::restart_lookback_s).
  EstimatorState restartState(const EstimatorState& previous);
  void rejectOutliers();
  /// Reprojection error [px] of each observation (anchor left excluded); nullopt: behind camera.
  std::vector<std::optional<double>> reprojectionErrorsPx(const FeatureTrack& track) const;
  /// Every observation of the track projects in front of its camera at the current states.
  bool projectsInAllViews(const FeatureTrack& track) const;
  void holdGauge(const NavState& oldest_before);
  CameraPoses cameraPoses() const;
  EstimatorState stateOf(int slot) const;
  void updatePropagation();
  std::unique_ptr<ceres::CostFunction> makeBiasPrior() const;
  /// Leg factors can carry the window (legs enabled, kinematics and joint data given).
  bool legFactorsAvailable() const;
  /// Frames wait for joint data that the IMU has already passed (up to wait_for_data_s).
  bool waitingForLegData(TimeNs t_img) const;
  /// Joint positions at t: the local quadratic fit of legs.joint_smoothing_s where the samples
  /// allow it, else Hermite with velocities where given, else linear; nullopt if the samples do
  /// not bracket t within max_sample_gap_s.
  std::optional<legs::SmoothedJoints> jointsAt(TimeNs t_ns) const;
  /// The foot was in contact during the whole of [t_a, t_b] (zero-order hold of the samples).
  bool inContactOver(int leg, TimeNs t_a, TimeNs t_b) const;
  FootFrame footFrameAt(TimeNs t_img, std::optional<TimeNs> t_previous) const;
  void pruneLegData();
  struct LegTerm {
    LegFootPair pair;  ///< the LegFactor's measurement and weight L Gamma
    Eigen::Matrix3d sqrt_information = Eigen::Matrix3d::Identity();  ///< L, without Gamma
    int leg = 0;
    int slot_j = 0;
    std::shared_ptr<ceres::LossFunction> loss;  ///< leg_loss_ when made; null without a loss
  };
  /// Leg factors between slots j-1 and j, weighted at the current states (after updateLegWeight).
  std::vector<LegTerm> legFactors(int j) const;
  /// chi^2 = |L r_L|^2 of the term at the current states (the slip gate's statistic).
  double legChi2(const LegTerm& term) const;
  void updateLegWeight();

  EstimatorOptions options_;
  std::function<void(const FrameResult&)> frame_callback_;
  std::function<void(const EstimatorState&)> imu_rate_callback_;

  std::deque<ImuSample> imu_;  ///< samples not yet older than the newest frame
  std::deque<vision::FrameFeatures> frame_queue_;
  WindowState window_;
  FeatureManager features_;
  int newest_ = -1;  ///< slot of the newest frame; -1: empty window
  bool initialized_ = false;
  int reset_count_ = 0;
  int lost_frames_ = 0;
  std::optional<TimeNs> vision_lost_since_;  ///< set: in the leg-inertial fall-back (kLegInertial)
  int unusable_images_ = 0;                  ///< consecutive frames whose image was refused
  std::optional<TimeNs> unusable_since_;
  std::deque<EstimatorState> recent_states_;      ///< output states, newest last (rememberState)
  std::optional<EstimatorState> restart_anchor_;  ///< the state the last reset restarted from
  std::optional<EstimatorState> restart_from_;    ///< last good state after a reset
  Eigen::Vector3d bias_prior_accel_ = Eigen::Vector3d::Zero();  ///< biases the first window is
  Eigen::Vector3d bias_prior_gyro_ = Eigen::Vector3d::Zero();   ///< held to (before any prior)

  std::vector<std::array<double, 1>> inverse_depth_;  ///< blocks of the last optimization
  std::vector<std::uint64_t> inverse_depth_ids_;
  std::shared_ptr<const MarginalizationPrior> prior_;
  std::vector<double*> prior_blocks_;  ///< current addresses of the prior's blocks
  std::unique_ptr<ceres::LossFunction> reprojection_loss_;
  imu::ImuNoise preintegration_noise_;  ///< options_.imu_noise, inflated
  PoseManifold pose_manifold_;

  std::shared_ptr<const legs::LegKinematics> kinematics_;
  std::deque<JointState> joints_;
  std::deque<ContactState> contacts_;
  AdaptiveWeight leg_weight_;  ///< Gamma of the current window (identity unless adaptive)
  /// The leg factors' Gamma (leg_weight_'s, or the fixed weight) and their loss, whose scale is
  /// loss_scale times weightGain(Gamma) (robust_loss.hpp); both set by updateLegWeight.
  Eigen::Matrix3d leg_gamma_ = Eigen::Matrix3d::Identity();
  std::shared_ptr<ceres::LossFunction> leg_loss_;

  std::optional<EstimatorState> propagated_;  ///< IMU-rate state
  std::optional<ImuSample> last_propagated_sample_;
};

}  // namespace walkvio::estimator
