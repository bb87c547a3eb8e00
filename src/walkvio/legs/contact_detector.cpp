#include "walkvio/legs/contact_detector.hpp"

#include <cmath>

#include "walkvio/core/errors.hpp"

namespace walkvio::legs {

namespace {

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

bool finiteAtLeast(double v, double min) { return std::isfinite(v) && v >= min; }

void validate(const ContactOptions& o) {
  const auto fail = [](const std::string& what) {
    throw InvalidArgument("ContactOptions: " + what);
  };
  if (!finiteAtLeast(o.force_off_N, 0.0) || !finiteAtLeast(o.force_on_N, o.force_off_N)) {
    fail("need 0 <= force_off_N <= force_on_N");
  }
  if (!finiteAtLeast(o.min_hold_s, 0.0)) fail("min_hold_s must be >= 0");
  if (!std::isfinite(o.force_mid_N)) fail("force_mid_N must be finite");
  if (!finiteAtLeast(o.force_scale_N, 0.0) || o.force_scale_N == 0.0) {
    fail("force_scale_N must be > 0");
  }
  const double half_band = 0.5 * o.probability_band;
  if (!finiteAtLeast(o.probability_band, 0.0) || !(o.probability_threshold - half_band > 0.0) ||
      !(o.probability_threshold + half_band < 1.0)) {
    fail("need 0 < probability_threshold -/+ probability_band / 2 < 1");
  }
  if (!finiteAtLeast(o.kinematic_weight, 0.0)) fail("kinematic_weight must be >= 0");
  if (!finiteAtLeast(o.kinematic_sigma_m_s, 0.0) || o.kinematic_sigma_m_s == 0.0) {
    fail("kinematic_sigma_m_s must be > 0");
  }
}

}  // namespace

ContactDetector::ContactDetector(const ContactOptions& options) : options_(options) {
  validate(options_);
}

ContactState ContactDetector::update(const FootForces& forces) { return step(forces, nullptr); }

ContactState ContactDetector::updateWithKinematics(const FootForces& forces,
                                                   const FootKinematics& kinematics) {
  if (options_.source != ContactSource::kProbability) {
    throw InvalidArgument("ContactDetector: the kinematic term needs source 'probability', not '" +
                          toString(options_.source) + "'");
  }
  return step(forces, &kinematics);
}

std::array<double, kNumLegs> ContactDetector::forceLogOdds(const FootForces& forces) const {
  std::array<double, kNumLegs> log_odds{};
  for (std::size_t l = 0; l < log_odds.size(); ++l) {
    log_odds[l] = (forces.force_body_N[l].norm() - options_.force_mid_N) / options_.force_scale_N;
  }
  return log_odds;
}

std::array<double, kNumLegs> ContactDetector::kinematicLogOdds(
    const std::array<double, kNumLegs>& force_log_odds, const FootKinematics& kinematics,
    bool first) const {
  const double threshold_log_odds =
      std::log(options_.probability_threshold / (1.0 - options_.probability_threshold));
  std::array<Eigen::Vector3d, kNumLegs> u;
  std::array<bool, kNumLegs> stance{};
  for (std::size_t l = 0; l < u.size(); ++l) {
    u[l] = kinematics.v_body_foot[l] + kinematics.omega_body.cross(kinematics.p_body_foot[l]);
    stance[l] = (first || reported_[l]) && force_log_odds[l] >= threshold_log_odds;
  }
  const double two_sigma_sq = 2.0 * options_.kinematic_sigma_m_s * options_.kinematic_sigma_m_s;
  std::array<double, kNumLegs> k{};
  for (std::size_t l = 0; l < k.size(); ++l) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (std::size_t m = 0; m < u.size(); ++m) {
      if (m == l || !stance[m]) continue;
      sum += u[m];
      ++count;
    }
    if (count == 0) continue;
    const double d_sq = (u[l] - sum / count).squaredNorm();
    k[l] = options_.kinematic_weight * (2.0 * std::exp(-d_sq / two_sigma_sq) - 1.0);
  }
  return k;
}

ContactDetector::HysteresisInput ContactDetector::hysteresisInput(const FootForces& forces,
                                                                  const FootKinematics* kinematics,
                                                                  bool first) const {
  HysteresisInput in;
  std::array<double, kNumLegs>& value = in.value;
  if (options_.source == ContactSource::kForce) {
    for (std::size_t l = 0; l < value.size(); ++l) value[l] = forces.force_body_N[l].norm();
    in.on = options_.force_on_N;
    in.off = options_.force_off_N;
    in.initial = 0.5 * (in.on + in.off);
  } else {
    const std::array<double, kNumLegs> force_term = forceLogOdds(forces);
    std::array<double, kNumLegs> kinematic_term{};
    if (kinematics != nullptr) kinematic_term = kinematicLogOdds(force_term, *kinematics, first);
    for (std::size_t l = 0; l < value.size(); ++l) {
      value[l] = sigmoid(force_term[l] + kinematic_term[l]);
    }
    in.on = options_.probability_threshold + 0.5 * options_.probability_band;
    in.off = options_.probability_threshold - 0.5 * options_.probability_band;
    in.initial = options_.probability_threshold;
  }
  return in;
}

ContactState ContactDetector::step(const FootForces& forces, const FootKinematics* kinematics) {
  if (options_.source == ContactSource::kFlags) {
    throw InvalidArgument(
        "ContactDetector: source 'flags' takes contacts.csv as is; forces are not used");
  }
  if (last_t_ns_ && forces.t_ns <= *last_t_ns_) {
    throw InvalidArgument("ContactDetector: force samples must come in increasing time order");
  }
  const bool first = !last_t_ns_;
  last_t_ns_ = forces.t_ns;

  const HysteresisInput input = hysteresisInput(forces, kinematics, first);
  const std::array<double, kNumLegs>& value = input.value;
  const double on = input.on;
  const double off = input.off;
  const double initial = input.initial;

  const auto hold_ns = static_cast<TimeNs>(std::llround(options_.min_hold_s * 1e9));
  ContactState out;
  out.t_ns = forces.t_ns;
  for (std::size_t l = 0; l < value.size(); ++l) {
    bool& state = hysteresis_state_[l];
    const bool starts = options_.source == ContactSource::kForce ? value[l] > on : value[l] >= on;
    if (first) {
      state = value[l] >= initial;
      reported_[l] = state;
    } else if (state && value[l] < off) {
      state = false;
    } else if (!state && starts) {
      state = true;
    }
    if (state == reported_[l]) {
      change_since_ns_[l].reset();
    } else {
      if (!change_since_ns_[l]) change_since_ns_[l] = forces.t_ns;
      if (forces.t_ns - *change_since_ns_[l] >= hold_ns) {
        reported_[l] = state;
        change_since_ns_[l].reset();
      }
    }
    out.in_contact[l] = reported_[l];
    probability_[l] =
        options_.source == ContactSource::kForce ? (reported_[l] ? 1.0 : 0.0) : value[l];
  }
  return out;
}

std::vector<ContactState> detectContacts(const std::vector<FootForces>& forces,
                                         const ContactOptions& options) {
  ContactDetector detector(options);
  std::vector<ContactState> contacts;
  contacts.reserve(forces.size());
  for (const FootForces& f : forces) contacts.push_back(detector.update(f));
  return contacts;
}

std::string toString(ContactSource source) {
  switch (source) {
    case ContactSource::kFlags:
      return "flags";
    case ContactSource::kForce:
      return "force";
    case ContactSource::kProbability:
      return "probability";
  }
  throw InvalidArgument("toString: unknown ContactSource");
}

ContactSource contactSourceFromString(const std::string& name) {
  for (ContactSource s :
       {ContactSource::kFlags, ContactSource::kForce, ContactSource::kProbability}) {
    if (toString(s) == name) return s;
  }
  throw InvalidArgument("unknown contact source '" + name +
                        "' (expected flags, force or probability)");
}

}  // namespace walkvio::legs
