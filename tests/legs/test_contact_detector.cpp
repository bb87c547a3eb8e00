// Contact detection: force hysteresis, debounce, the probability model and its kinematic term,
// option checks and source names.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "walkvio/core/errors.hpp"
#include "walkvio/legs/contact_detector.hpp"

namespace walkvio::legs {
namespace {

constexpr TimeNs kStepNs = 2'000'000;  // 500 Hz

/// The same |f| on every foot, as a vertical body-frame force.
FootForces uniform(TimeNs t_ns, double force_N) {
  FootForces f;
  f.t_ns = t_ns;
  for (auto& v : f.force_body_N) v = Eigen::Vector3d(0.0, 0.0, force_N);
  return f;
}

ContactOptions forceOptions() {
  ContactOptions o;
  o.source = ContactSource::kForce;
  return o;
}

/// Number of state changes of leg 0 over a force sequence (one sample every kStepNs).
int toggles(const std::vector<double>& force_N, const ContactOptions& o) {
  ContactDetector d(o);
  int changes = 0;
  bool previous = false;
  for (std::size_t i = 0; i < force_N.size(); ++i) {
    const bool now = d.update(uniform(static_cast<TimeNs>(i) * kStepNs, force_N[i])).in_contact[0];
    if (i > 0 && now != previous) ++changes;
    previous = now;
  }
  return changes;
}

TEST(ContactDetector, ForceHysteresisStartsAboveOnAndEndsBelowOff) {
  ContactDetector d(forceOptions());  // on 12 N, off 6 N
  const std::vector<std::pair<double, bool>> sequence{
      {0.0, false}, {9.0, false}, {12.0, false}, {12.5, true}, {9.0, true},
      {6.0, true},  {5.9, false}, {11.9, false}, {30.0, true}, {0.0, false}};
  TimeNs t = 0;
  for (const auto& [force, expected] : sequence) {
    const ContactState s = d.update(uniform(t, force));
    EXPECT_EQ(s.t_ns, t);
    for (int l = 0; l < kNumLegs; ++l) {
      EXPECT_EQ(s.in_contact[static_cast<std::size_t>(l)], expected) << force << " N, leg " << l;
      EXPECT_EQ(d.probability()[static_cast<std::size_t>(l)], expected ? 1.0 : 0.0);
    }
    t += kStepNs;
  }
}

TEST(ContactDetector, ForceHoveringBetweenOffAndOnDoesNotToggle) {
  // 7..11 N, inside the (6, 12) N band, after a clear touchdown and after a clear lift-off.
  std::vector<double> force{30.0};
  for (int i = 0; i < 500; ++i) force.push_back(9.0 + 2.0 * std::sin(0.37 * i));
  force.push_back(0.0);
  for (int i = 0; i < 500; ++i) force.push_back(9.0 + 2.0 * std::sin(0.37 * i));
  EXPECT_EQ(toggles(force, forceOptions()), 1);
  // Without a band the same signal chatters: the test above can fail.
  ContactOptions no_band = forceOptions();
  no_band.force_on_N = no_band.force_off_N = 9.0;
  EXPECT_GT(toggles(force, no_band), 100);
}

TEST(ContactDetector, FirstSampleStartsAtTheMiddleOfTheBand) {
  for (const auto& [force, expected] : {std::pair{8.9, false}, std::pair{9.0, true}}) {
    ContactDetector d(forceOptions());
    EXPECT_EQ(d.update(uniform(0, force)).in_contact[2], expected) << force;
  }
}

TEST(ContactDetector, LegsAreIndependentAndMagnitudeOnlyForcesWork) {
  ContactDetector d(forceOptions());
  FootForces f;
  f.magnitude_only = true;
  f.force_body_N = {Eigen::Vector3d(0, 0, 20), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 13),
                    Eigen::Vector3d(0, 0, 3)};
  const ContactState s = d.update(f);
  EXPECT_TRUE(s.in_contact[0]);
  EXPECT_FALSE(s.in_contact[1]);
  EXPECT_TRUE(s.in_contact[2]);
  EXPECT_FALSE(s.in_contact[3]);
  // A 3D force counts by its norm: (8, 0, 10.5) has |f| = 13.2 N > 12 N, its z alone does not.
  f.t_ns = kStepNs;
  f.force_body_N[1] = Eigen::Vector3d(8.0, 0.0, 10.5);
  EXPECT_TRUE(d.update(f).in_contact[1]);
}

TEST(ContactDetector, DebounceNeedsTheChangeToPersist) {
  ContactOptions o = forceOptions();
  o.min_hold_s = 0.02;  // 10 samples of 2 ms
  // Off; a 10 ms spike (5 samples) is ignored; a step at sample 20 is reported at sample 30.
  std::vector<double> force(60, 0.0);
  for (int i = 5; i < 10; ++i) force[static_cast<std::size_t>(i)] = 50.0;
  for (int i = 20; i < 60; ++i) force[static_cast<std::size_t>(i)] = 50.0;
  ContactDetector d(o);
  std::vector<bool> state;
  for (std::size_t i = 0; i < force.size(); ++i) {
    state.push_back(d.update(uniform(static_cast<TimeNs>(i) * kStepNs, force[i])).in_contact[3]);
  }
  for (int i = 0; i < 30; ++i) EXPECT_FALSE(state[static_cast<std::size_t>(i)]) << i;
  for (int i = 30; i < 60; ++i) EXPECT_TRUE(state[static_cast<std::size_t>(i)]) << i;
  // The same input without debouncing follows the spike.
  ContactOptions no_hold = forceOptions();
  ContactDetector plain(no_hold);
  int on_during_spike = 0;
  for (std::size_t i = 0; i < 12; ++i) {
    on_during_spike +=
        plain.update(uniform(static_cast<TimeNs>(i) * kStepNs, force[i])).in_contact[3];
  }
  EXPECT_EQ(on_during_spike, 5);
}

TEST(ContactDetector, DetectContactsMatchesTheStreamingForm) {
  std::vector<FootForces> forces;
  for (int i = 0; i < 200; ++i) {
    FootForces f;
    f.t_ns = i * kStepNs;
    for (int l = 0; l < kNumLegs; ++l) {
      f.force_body_N[static_cast<std::size_t>(l)] =
          Eigen::Vector3d(0.0, 0.0, 40.0 * std::max(0.0, std::sin(0.05 * i + l)));
    }
    forces.push_back(f);
  }
  const auto batch = detectContacts(forces, forceOptions());
  ContactDetector d(forceOptions());
  ASSERT_EQ(batch.size(), forces.size());
  int in_contact = 0;
  for (std::size_t i = 0; i < forces.size(); ++i) {
    const ContactState s = d.update(forces[i]);
    EXPECT_EQ(s.in_contact, batch[i].in_contact) << i;
    EXPECT_EQ(s.t_ns, forces[i].t_ns);
    in_contact += s.in_contact[0];
  }
  EXPECT_GT(in_contact, 40);
  EXPECT_LT(in_contact, 160);
}

ContactOptions probabilityOptions() {
  ContactOptions o;
  o.source = ContactSource::kProbability;
  return o;
}

TEST(ContactDetector, ProbabilityIsASigmoidOfForceAndMonotone) {
  const ContactOptions o = probabilityOptions();
  double previous = 0.0;
  for (double force = 0.0; force <= 100.0; force += 0.5) {
    ContactDetector d(o);
    d.update(uniform(0, force));
    const double p = d.probability()[1];
    EXPECT_GT(p, previous) << force;
    EXPECT_LE(p, 1.0);
    EXPECT_NEAR(p, 1.0 / (1.0 + std::exp(-(force - o.force_mid_N) / o.force_scale_N)), 1e-15);
    previous = p;
  }
  ContactDetector at_mid(o);
  at_mid.update(uniform(0, o.force_mid_N));
  EXPECT_DOUBLE_EQ(at_mid.probability()[0], 0.5);
}

TEST(ContactDetector, ProbabilityHysteresisUsesTheBand) {
  // threshold 0.5, band 0.4: starts at p >= 0.7, ends at p < 0.3.
  const ContactOptions o = probabilityOptions();
  const auto force_at = [&](double p) {
    return o.force_mid_N + o.force_scale_N * std::log(p / (1.0 - p));
  };
  ContactDetector d(o);
  const std::vector<std::pair<double, bool>> sequence{{0.1, false},  {0.6, false}, {0.69, false},
                                                      {0.71, true},  {0.4, true},  {0.31, true},
                                                      {0.29, false}, {0.5, false}};
  TimeNs t = 0;
  for (const auto& [p, expected] : sequence) {
    EXPECT_EQ(d.update(uniform(t, force_at(p))).in_contact[0], expected) << p;
    EXPECT_NEAR(d.probability()[0], p, 1e-12);
    t += kStepNs;
  }
}

/// A trot instant: LF and RH in stance (at rest in the world), RF and LH swinging forward.
FootKinematics trotKinematics() {
  FootKinematics k;
  k.omega_body = Eigen::Vector3d(0.05, -0.1, 0.4);
  const Eigen::Vector3d v_body(0.5, 0.1, 0.0);
  k.p_body_foot = {Eigen::Vector3d(0.35, 0.2, -0.45), Eigen::Vector3d(0.33, -0.2, -0.40),
                   Eigen::Vector3d(-0.35, 0.2, -0.41), Eigen::Vector3d(-0.36, -0.21, -0.46)};
  for (std::size_t l = 0; l < k.p_body_foot.size(); ++l) {
    k.v_body_foot[l] = -v_body - k.omega_body.cross(k.p_body_foot[l]);
  }
  k.v_body_foot[1] += Eigen::Vector3d(1.2, 0.0, 0.3);
  k.v_body_foot[2] += Eigen::Vector3d(1.1, 0.05, -0.2);
  return k;
}

TEST(ContactDetector, KinematicTermFollowsTheStanceFeetEvenWhileTurning) {
  const ContactOptions o = probabilityOptions();
  const FootKinematics k = trotKinematics();
  const auto logit = [&](double force) { return (force - o.force_mid_N) / o.force_scale_N; };
  const auto sigmoid = [](double x) { return 1.0 / (1.0 + std::exp(-x)); };
  const auto forces = [](TimeNs t_ns, double lf, double rf, double lh, double rh) {
    FootForces f;
    f.t_ns = t_ns;
    f.force_body_N = {Eigen::Vector3d(0, 0, lf), Eigen::Vector3d(0, 0, rf),
                      Eigen::Vector3d(0, 0, lh), Eigen::Vector3d(0, 0, rh)};
    return f;
  };
  // 1: a normal trot sample; 2: the swing feet see a spurious 15 N (alone: p = 0.88, contact);
  // 3: LF's load drops to 5 N (alone: p = 0.21, contact ends) while it is still at rest.
  const std::vector<FootForces> sequence{forces(0, 60, 1, 1, 60), forces(kStepNs, 60, 15, 15, 60),
                                         forces(2 * kStepNs, 5, 15, 15, 60)};
  ContactDetector force_only(o);
  ContactDetector with_kinematics(o);
  std::vector<ContactState> alone;
  std::vector<ContactState> kin;
  std::vector<std::array<double, kNumLegs>> p;
  for (const FootForces& f : sequence) {
    alone.push_back(force_only.update(f));
    kin.push_back(with_kinematics.updateWithKinematics(f, k));
    p.push_back(with_kinematics.probability());
  }
  const std::array<bool, kNumLegs> stance_pair{true, false, false, true};
  EXPECT_EQ(kin[0].in_contact, stance_pair);
  // LF agrees exactly with RH although the body turns at 0.4 rad/s: k = +w.
  EXPECT_NEAR(p[0][0], sigmoid(logit(60.0) + o.kinematic_weight), 1e-12);
  // The spurious forces fool the force-only detector, not the kinematic term (k close to -w).
  EXPECT_TRUE(alone[1].in_contact[1]);
  EXPECT_TRUE(alone[1].in_contact[2]);
  EXPECT_EQ(kin[1].in_contact, stance_pair);
  EXPECT_LT(p[1][1], sigmoid(logit(15.0) - 0.9 * o.kinematic_weight));
  // The weakly loaded stance foot is kept by its agreement with RH.
  EXPECT_FALSE(alone[2].in_contact[0]);
  EXPECT_EQ(kin[2].in_contact, stance_pair);
  EXPECT_NEAR(p[2][0], sigmoid(logit(5.0) + o.kinematic_weight), 1e-12);
}

TEST(ContactDetector, KinematicTermIsNeutralWithoutOtherStanceFeet) {
  const ContactOptions o = probabilityOptions();
  FootForces f;
  f.force_body_N = {Eigen::Vector3d(0, 0, 30), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 2),
                    Eigen::Vector3d(0, 0, 3)};
  ContactDetector with_kinematics(o);
  ContactDetector force_only(o);
  with_kinematics.updateWithKinematics(f, trotKinematics());
  force_only.update(f);
  EXPECT_DOUBLE_EQ(with_kinematics.probability()[0], force_only.probability()[0]);
  // The other feet see LF as their reference: they move relative to it, so p drops.
  EXPECT_LT(with_kinematics.probability()[1], force_only.probability()[1]);
}

TEST(ContactDetector, RejectsMisuse) {
  ContactDetector flags(ContactOptions{});
  EXPECT_THROW(flags.update(uniform(0, 10.0)), InvalidArgument);
  ContactDetector force(forceOptions());
  EXPECT_THROW(force.updateWithKinematics(uniform(0, 10.0), FootKinematics{}), InvalidArgument);
  force.update(uniform(kStepNs, 10.0));
  EXPECT_THROW(force.update(uniform(kStepNs, 10.0)), InvalidArgument);
  EXPECT_THROW(force.update(uniform(0, 10.0)), InvalidArgument);
  EXPECT_THROW(detectContacts({uniform(0, 1.0)}, ContactOptions{}), InvalidArgument);
}

TEST(ContactDetector, RejectsInconsistentOptions) {
  const auto bad = [](auto edit) {
    ContactOptions o = forceOptions();
    edit(o);
    EXPECT_THROW(ContactDetector{o}, InvalidArgument);
  };
  bad([](ContactOptions& o) { o.force_off_N = 20.0; });  // above force_on_N
  bad([](ContactOptions& o) { o.force_off_N = -1.0; });
  bad([](ContactOptions& o) { o.min_hold_s = -0.1; });
  bad([](ContactOptions& o) { o.force_scale_N = 0.0; });
  bad([](ContactOptions& o) { o.probability_threshold = 0.1; });  // 0.1 - 0.2 < 0
  bad([](ContactOptions& o) { o.probability_band = -0.1; });
  bad([](ContactOptions& o) { o.kinematic_sigma_m_s = 0.0; });
  bad([](ContactOptions& o) { o.kinematic_weight = std::nan(""); });
  EXPECT_NO_THROW(ContactDetector{forceOptions()});
}

TEST(ContactSourceNames, RoundTripAndUnknownNameThrows) {
  for (ContactSource s :
       {ContactSource::kFlags, ContactSource::kForce, ContactSource::kProbability}) {
    EXPECT_EQ(contactSourceFromString(toString(s)), s);
  }
  EXPECT_EQ(toString(ContactSource::kProbability), "probability");
  EXPECT_EQ(contactSourceFromString("force"), ContactSource::kForce);
  try {
    contactSourceFromString("Force");
    ADD_FAILURE() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("'Force'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(contactSourceFromString(""), InvalidArgument);
}

}  // namespace
}  // namespace walkvio::legs
