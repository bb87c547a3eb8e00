#pragma once
// Foot contact detection from foot forces, per leg (LF RF LH RH), for the leg kinematic factor,
// which needs each foot's contact state over a whole frame interval.
//
// kFlags        the dataset's contacts.csv is used as is; this detector is not involved.
// kForce        |f| (the norm of the body-frame force, or the magnitude when only |f| is known)
//               with hysteresis: contact starts when |f| > force_on_N and ends when |f| <
//               force_off_N; a force hovering in between keeps the current state. The first sample
//               starts a foot in contact iff |f| >= (force_on_N + force_off_N) / 2.
// kProbability  (beyond the paper) logit(p) = (|f| - force_mid_N) / force_scale_N + k, where k is
//               the kinematic term below (k = 0 for update()). Contact starts at
//               p >= probability_threshold + probability_band / 2 and ends at
//               p < probability_threshold - probability_band / 2; the first sample starts a foot in
//               contact iff p >= probability_threshold.
//
// Kinematic term (updateWithKinematics). A stance foot is at rest in the world, so in the body
// frame v_body_foot = -v_body - omega_body x p_body_foot (v_body = R_world_body^T v_world_body):
//     u_l = v_body_foot_l + omega_body x p_body_foot_l = -v_body   for every stance foot l.
// The stance set: feet reported in contact at the previous sample (any foot at the first sample)
// whose force term alone now gives p >= probability_threshold, so a swing foot with a spurious
// force is no reference. For foot l, u_ref = mean of u over the other feet of the stance set,
//     d = |u_l - u_ref|,   k = kinematic_weight * (2 exp(-d^2 / (2 kinematic_sigma_m_s^2)) - 1),
// in [-w, w]: agreeing with the other stance feet raises the contact log-odds by up to w; a foot
// moving relative to them (swing, slip) lowers it by up to w. No other stance foot: k = 0.
//
// Debounce (all sources but kFlags): a change of the hysteresis state is reported once it has
// persisted for min_hold_s, so a reported change is late by min_hold_s; 0 switches debouncing off.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "walkvio/core/time.hpp"
#include "walkvio/core/types.hpp"

namespace walkvio::legs {

enum class ContactSource { kFlags, kForce, kProbability };

struct ContactOptions {
  ContactSource source = ContactSource::kFlags;
  double force_on_N = 12.0;    ///< kForce: |f| above: contact starts (hysteresis)
  double force_off_N = 6.0;    ///< kForce: |f| below: contact ends
  double min_hold_s = 0.0;     ///< a state change must persist this long (debounce); 0 = off
  double force_mid_N = 9.0;    ///< kProbability: |f| at p = 0.5 (without the kinematic term)
  double force_scale_N = 3.0;  ///< kProbability: |f| change per unit of log-odds
  double probability_threshold = 0.5;  ///< kProbability: contact at p >= threshold
  double probability_band = 0.4;       ///< kProbability: hysteresis width in p around it
  double kinematic_weight = 2.0;       ///< kProbability: max |k| of the kinematic log-odds
  double kinematic_sigma_m_s = 0.15;   ///< kProbability: velocity disagreement scale [m/s]
};

/// Body-frame foot kinematics at one instant, for the kinematic term of kProbability.
struct FootKinematics {
  std::array<Eigen::Vector3d, kNumLegs> p_body_foot{};   ///< foot positions [m]
  std::array<Eigen::Vector3d, kNumLegs> v_body_foot{};   ///< d/dt p_body_foot (J qdot) [m/s]
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();  ///< body angular rate [rad/s]
};

/// Per-foot contact state over time. Feed force samples in increasing time order.
class ContactDetector {
 public:
  /// Throws InvalidArgument for inconsistent options (force_off_N > force_on_N, a band that leaves
  /// (0, 1), non-positive scales, negative hold time or weight).
  explicit ContactDetector(const ContactOptions& options);

  /// kForce / kProbability without the kinematic term. Throws InvalidArgument for kFlags or for a
  /// stamp not after the previous one.
  ContactState update(const FootForces& forces);

  /// kProbability with the kinematic term. Throws InvalidArgument for any other source.
  ContactState updateWithKinematics(const FootForces& forces, const FootKinematics& kinematics);

  /// The last p per leg (the reported state as 1 / 0 for kForce); 0 before the first update.
  const std::array<double, kNumLegs>& probability() const { return probability_; }

  const ContactOptions& options() const { return options_; }

 private:
  /// Per leg: the value the hysteresis acts on and its start / end / first-sample levels.
  struct HysteresisInput {
    std::array<double, kNumLegs> value{};
    double on = 0.0;
    double off = 0.0;
    double initial = 0.0;
  };

  ContactState step(const FootForces& forces, const FootKinematics* kinematics);
  /// The hysteresis input of the configured source (force norm or contact probability).
  HysteresisInput hysteresisInput(const FootForces& forces, const FootKinematics* kinematics,
                                  bool first) const;
  std::array<double, kNumLegs> forceLogOdds(const FootForces& forces) const;
  std::array<double, kNumLegs> kinematicLogOdds(const std::array<double, kNumLegs>& force_log_odds,
                                                const FootKinematics& kinematics, bool first) const;

  ContactOptions options_;
  std::optional<TimeNs> last_t_ns_;
  std::array<bool, kNumLegs> hysteresis_state_{};
  std::array<bool, kNumLegs> reported_{};
  std::array<std::optional<TimeNs>, kNumLegs> change_since_ns_{};
  std::array<double, kNumLegs> probability_{};
};

/// Batch form: the contact state at each force sample (kForce / kProbability).
std::vector<ContactState> detectContacts(const std::vector<FootForces>& forces,
                                         const ContactOptions& options);

/// "flags", "force", "probability".
std::string toString(ContactSource source);
/// The inverse of toString; throws InvalidArgument naming the accepted names.
ContactSource contactSourceFromString(const std::string& name);

}  // namespace walkvio::legs
