#pragma once
// Joint encoders, contact flags and foot forces of the generator, all at the encoder rate:
//   theta_meas = theta(t) + sigma_theta n,   dtheta_meas = dtheta(t) + sigma_dtheta n,
//   f_meas = f_body(t) + sigma_f n  (per component, body frame),   contacts exact.
// Random streams: "encoders" (positions then velocities, joint order, sample order) and
// "foot_forces" (LF RF LH RH, x y z), each from deriveSeed(seed, name).

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "walkvio/core/types.hpp"
#include "walkvio/sim/rng.hpp"
#include "walkvio/sim/sensor_config.hpp"

namespace walkvio::sim {

class EncoderModel {
 public:
  /// robot_encoder_noise_rad is used when config.position_noise_rad is negative.
  EncoderModel(const EncoderConfig& config, double robot_encoder_noise_rad, std::uint64_t seed);

  TimeNs periodNs() const { return period_ns_; }
  /// The encoder noise actually applied [rad].
  double positionNoiseRad() const { return position_noise_rad_; }
  const EncoderConfig& config() const { return config_; }

  /// Noisy joint state; draws from the "encoders" stream (call in time order).
  JointState measureJoints(TimeNs t_ns, const Eigen::VectorXd& position_rad,
                           const Eigen::VectorXd& velocity_rad_s);
  /// Noisy foot forces; draws from the "foot_forces" stream (call in time order).
  FootForces measureForces(TimeNs t_ns, const std::array<Eigen::Vector3d, kNumLegs>& force_body_N);

 private:
  EncoderConfig config_;
  double position_noise_rad_ = 0.0;
  TimeNs period_ns_ = 0;
  Rng joint_rng_;
  Rng force_rng_;
};

}  // namespace walkvio::sim
