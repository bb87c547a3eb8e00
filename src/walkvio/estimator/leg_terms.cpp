// The leg terms: joint and contact buffers, foot points at the window frames, the leg factors
// r_L between consecutive frames with their weight L Gamma and loss (see leg_terms.hpp).
#include "walkvio/estimator/leg_terms.hpp"

#include <cmath>

#include "walkvio/core/log.hpp"
#include "walkvio/estimator/factors/robust_loss.hpp"
#include "walkvio/legs/joint_interpolation.hpp"

namespace walkvio::estimator {

LegTerms::LegTerms(const EstimatorOptions& options)
    : options_(options.legs), use_vision_(options.use_vision) {}

void LegTerms::setKinematics(std::shared_ptr<const legs::LegKinematics> kinematics) {
  kinematics_ = std::move(kinematics);
}

bool LegTerms::addJoints(const JointState& joints) {
  if (!kinematics_) return false;
  const auto n = static_cast<Eigen::Index>(kinematics_->numJoints());
  if (joints.position_rad.size() != n ||
      (joints.velocity_rad_s.size() != 0 && joints.velocity_rad_s.size() != n)) {
    log::warn("joint state at {} ns has {} positions, the robot {} joints: dropped", joints.t_ns,
              joints.position_rad.size(), n);
    return false;
  }
  if (!joints.position_rad.allFinite() || !joints.velocity_rad_s.allFinite()) {
    log::warn("joint state at {} ns is not finite: dropped", joints.t_ns);
    return false;
  }
  if (!joints_.empty() && joints.t_ns <= joints_.back().t_ns) {
    log::warn("joint state at {} ns is not after the previous one: dropped", joints.t_ns);
    return false;
  }
  joints_.push_back(joints);
  return true;
}

bool LegTerms::addContact(const ContactState& contact) {
  if (!contacts_.empty() && contact.t_ns <= contacts_.back().t_ns) {
    log::warn("contact state at {} ns is not after the previous one: dropped", contact.t_ns);
    return false;
  }
  contacts_.push_back(contact);
  return true;
}

bool LegTerms::available() const { return options_.enabled && kinematics_ && !joints_.empty(); }

bool LegTerms::waitingForData(TimeNs t_img, TimeNs t_imu) const {
  if (!available()) return false;
  // With smoothing, the fit wants samples up to t_img + h.
  const TimeNs t_needed = t_img + secondsToNs(options_.joint_smoothing_s);
  const bool behind = joints_.back().t_ns < t_needed ||
                      (!contacts_.empty() && contacts_.back().t_ns < t_img);
  return behind && t_imu < t_img + secondsToNs(options_.wait_for_data_s);
}

std::optional<legs::SmoothedJoints> LegTerms::jointsAt(TimeNs t) const {
  const TimeNs max_gap = secondsToNs(options_.max_sample_gap_s);
  if (options_.joint_smoothing_s > 0.0) {
    auto fit =
        legs::smoothJointPositions(joints_, t, secondsToNs(options_.joint_smoothing_s), max_gap);
    if (fit) return fit;
  }
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    const JointState& b = joints_[k];
    if (b.t_ns < t) continue;
    if (b.t_ns == t) return legs::SmoothedJoints{b.position_rad, 1.0};
    if (k == 0 || b.t_ns - joints_[k - 1].t_ns > max_gap) return std::nullopt;
    return legs::SmoothedJoints{legs::interpolateJointPositions(joints_[k - 1], b, t), 1.0};
  }
  return std::nullopt;
}

bool LegTerms::inContactOver(int leg, TimeNs t_a, TimeNs t_b) const {
  const TimeNs max_gap = secondsToNs(options_.max_sample_gap_s);
  const auto l = static_cast<std::size_t>(leg);
  std::optional<TimeNs> t_held;  // stamp of the sample holding at the current time
  for (const ContactState& c : contacts_) {
    if (c.t_ns <= t_a) {
      t_held = c.t_ns;
      if (!c.in_contact[l]) t_held.reset();
      continue;
    }
    if (!t_held || c.t_ns - *t_held > max_gap) return false;
    if (c.t_ns > t_b) return true;
    if (!c.in_contact[l]) return false;
    t_held = c.t_ns;
  }
  return t_held && t_b - *t_held <= max_gap;
}

FootFrame LegTerms::footFrameAt(TimeNs t_img, std::optional<TimeNs> t_previous) const {
  FootFrame feet;
  if (!options_.enabled || !kinematics_) return feet;
  const auto q = jointsAt(t_img);
  if (!q) return feet;
  const double sigma_rad = options_.encoder_noise_rad * q->noise_scale;
  feet.valid = true;
  for (int l = 0; l < kNumLegs; ++l) {
    const auto k = static_cast<std::size_t>(l);
    feet.s_body[k] = kinematics_->footPositionBody(l, q->position_rad);
    feet.cov_s[k] = kinematics_->footCovarianceBody(l, q->position_rad, sigma_rad, 0.0);
    feet.contact_since_previous[k] = t_previous && inContactOver(l, *t_previous, t_img);
  }
  return feet;
}

void LegTerms::prune(TimeNs t_keep) {
  // Later frames only need samples from t_keep on (plus the one before it), and the smoothing
  // window before it.
  const TimeNs t_keep_joints = t_keep - secondsToNs(options_.joint_smoothing_s);
  while (joints_.size() > 1 && joints_[1].t_ns <= t_keep_joints) joints_.pop_front();
  while (contacts_.size() > 1 && contacts_[1].t_ns <= t_keep) contacts_.pop_front();
}

void LegTerms::updateWeight(const SlidingWindow& window) {
  const LegOptions& o = options_;
  adaptive_weight_ = AdaptiveWeight{};
  if (o.enabled && o.adaptive && window.newest >= 1) {
    const auto& motion = window.frames.mean_pixel_motion;
    std::vector<Eigen::Vector2d> d(motion.begin(), motion.begin() + window.newest + 1);
    adaptive_weight_ =
        computeAdaptiveWeight(d, window.frames.T_body_cam_of(0).rotation(), o.adaptive_weight);
  }
  // The mode decides the fixed weight: vio-leg (cameras, also in its vision-loss fall-back) or
  // leg-inertial (no cameras at all).
  const double fixed = use_vision_ ? o.weight : o.leg_inertial_weight;
  gamma_ =
      o.adaptive ? adaptive_weight_.gamma : Eigen::Matrix3d(fixed * Eigen::Matrix3d::Identity());
  loss_ = makeRobustLoss(o.loss, o.loss_scale * weightGain(gamma_));
}

std::vector<LegTerm> LegTerms::factors(const SlidingWindow& window, int j) const {
  std::vector<LegTerm> terms;
  const LegOptions& o = options_;
  const WindowState& w = window.frames;
  const FootFrame& a = w.feet[static_cast<std::size_t>(j - 1)];
  const FootFrame& b = w.feet[static_cast<std::size_t>(j)];
  if (!o.enabled || !a.valid || !b.valid) return terms;
  const Se3 T_i = w.T_world_body(j - 1), T_j = w.T_world_body(j);
  const double dt = nsToSeconds(window.t(j) - window.t(j - 1));
  const double extra = 2.0 * o.foot_sigma_m * o.foot_sigma_m +
                       (o.slip_sigma_m_s * dt) * (o.slip_sigma_m_s * dt);
  for (int l = 0; l < kNumLegs; ++l) {
    const auto k = static_cast<std::size_t>(l);
    if (!b.contact_since_previous[k]) continue;
    LegTerm term;
    term.pair.s_i_body = a.s_body[k];
    term.pair.s_j_body = b.s_body[k];
    const Eigen::Matrix3d sigma =
        legResidualCovariance(T_i.rotation(), T_j.rotation(), a.cov_s[k], b.cov_s[k], extra);
    if (!squareRootInformation(sigma, &term.sqrt_information)) continue;
    term.pair.weight = term.sqrt_information * gamma_;
    term.leg = l;
    term.slot_j = j;
    term.loss = loss_;
    terms.push_back(std::move(term));
  }
  return terms;
}

double LegTerms::chi2(const SlidingWindow& window, const LegTerm& term) const {
  const Eigen::Vector3d r = legResidual(term.pair, window.frames.T_world_body(term.slot_j - 1),
                                        window.frames.T_world_body(term.slot_j));
  return (term.sqrt_information * r).squaredNorm();
}

}  // namespace walkvio::estimator
