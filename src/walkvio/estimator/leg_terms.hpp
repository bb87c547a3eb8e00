#pragma once
// The leg terms of the window (the paper's leg kinematic factor with its weight Gamma): the
// joint and contact buffers, the foot points s = lk(theta) and their covariances at the window
// frames (body frame), and the leg factors between consecutive frames j-1, j (LegFactor:
// r_L = s_j - R_wb_j^T (R_wb_i s_i + p_wb_i - p_wb_j), weight W = L Gamma) with their robust
// loss and the chi^2 = |L r_L|^2 of the slip gate. The math is in factors/leg_factor.hpp and
// adaptive_weight.hpp.

#include <ceres/loss_function.h>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "walkvio/core/types.hpp"
#include "walkvio/estimator/adaptive_weight.hpp"
#include "walkvio/estimator/estimator_options.hpp"
#include "walkvio/estimator/factors/leg_factor.hpp"
#include "walkvio/estimator/sliding_window.hpp"
#include "walkvio/legs/joint_smoothing.hpp"
#include "walkvio/legs/leg_kinematics.hpp"

namespace walkvio::estimator {

/// One leg factor of the window: foot `leg` between slots slot_j - 1 and slot_j.
struct LegTerm {
  LegFootPair pair;  ///< the LegFactor's measurement and weight L Gamma
  Eigen::Matrix3d sqrt_information = Eigen::Matrix3d::Identity();  ///< L, without Gamma
  int leg = 0;
  int slot_j = 0;
  std::shared_ptr<ceres::LossFunction> loss;  ///< the current leg loss; null without a loss
};

class LegTerms {
 public:
  explicit LegTerms(const EstimatorOptions& options);

  void setKinematics(std::shared_ptr<const legs::LegKinematics> kinematics);
  /// Buffers the sample; false (with a warning) when dropped: no kinematics, mis-sized,
  /// non-finite or not after the previous one.
  bool addJoints(const JointState& joints);
  /// Buffers the sample; false (with a warning) when not after the previous one.
  bool addContact(const ContactState& contact);

  /// Leg factors can carry the window (legs enabled, kinematics and joint data given).
  bool available() const;
  /// A frame at t_img waits for joint data the IMU (newest sample t_imu) has already passed,
  /// up to wait_for_data_s.
  bool waitingForData(TimeNs t_img, TimeNs t_imu) const;
  /// Joint positions at t: the local quadratic fit of legs.joint_smoothing_s where the samples
  /// allow it, else linear between the bracketing samples; nullopt if the samples do not bracket
  /// t within max_sample_gap_s.
  std::optional<legs::SmoothedJoints> jointsAt(TimeNs t_ns) const;
  /// The foot was in contact during the whole of [t_a, t_b] (zero-order hold of the samples).
  bool inContactOver(int leg, TimeNs t_a, TimeNs t_b) const;
  /// Foot points, covariances and contacts at a new window frame (previous frame at t_previous).
  FootFrame footFrameAt(TimeNs t_img, std::optional<TimeNs> t_previous) const;
  /// Drops the samples later frames (from t_keep on) no longer need.
  void prune(TimeNs t_keep);

  /// Gamma of the window (adaptive: from the frames' pixel motion; else the mode's fixed
  /// weight) and the loss scaled by its gain; to be called before factors().
  void updateWeight(const SlidingWindow& window);
  /// The adaptive weight of the window (identity unless adaptive).
  const AdaptiveWeight& adaptiveWeight() const { return adaptive_weight_; }
  /// Leg factors between slots j-1 and j, weighted at the current states.
  std::vector<LegTerm> factors(const SlidingWindow& window, int j) const;
  /// chi^2 = |L r_L|^2 of the term at the current states (the slip gate's statistic).
  double chi2(const SlidingWindow& window, const LegTerm& term) const;

 private:
  LegOptions options_;
  bool use_vision_ = true;
  std::shared_ptr<const legs::LegKinematics> kinematics_;
  std::deque<JointState> joints_;
  std::deque<ContactState> contacts_;
  AdaptiveWeight adaptive_weight_;  ///< Gamma of the current window (identity unless adaptive)
  /// The leg factors' Gamma (adaptive_weight_'s, or the fixed weight) and their loss, whose scale
  /// is loss_scale times weightGain(Gamma) (robust_loss.hpp); both set by updateWeight.
  Eigen::Matrix3d gamma_ = Eigen::Matrix3d::Identity();
  std::shared_ptr<ceres::LossFunction> loss_;
};

}  // namespace walkvio::estimator
