#include "walkvio/sim/encoder_model.hpp"

#include "walkvio/core/errors.hpp"

namespace walkvio::sim {

EncoderModel::EncoderModel(const EncoderConfig& config, double robot_encoder_noise_rad,
                           std::uint64_t seed)
    : config_(config),
      position_noise_rad_(config.position_noise_rad < 0.0 ? robot_encoder_noise_rad
                                                          : config.position_noise_rad),
      period_ns_(sim::periodNs(config.rate_hz, "encoders.rate_hz")),
      joint_rng_(deriveSeed(seed, "encoders")),
      force_rng_(deriveSeed(seed, "foot_forces")) {
  if (config.rate_hz < 100.0) throw InvalidArgument("encoders.rate_hz must be >= 100");
  if (!(position_noise_rad_ >= 0.0) || !(config.velocity_noise_rad_s >= 0.0) ||
      !(config.foot_force_noise_N >= 0.0)) {
    throw InvalidArgument("encoders: noise levels must be >= 0");
  }
}

JointState EncoderModel::measureJoints(TimeNs t_ns, const Eigen::VectorXd& position_rad,
                                       const Eigen::VectorXd& velocity_rad_s) {
  JointState js;
  js.t_ns = t_ns;
  js.position_rad = position_rad;
  js.velocity_rad_s = velocity_rad_s;
  for (Eigen::Index i = 0; i < js.position_rad.size(); ++i) {
    js.position_rad[i] += position_noise_rad_ * joint_rng_.normal();
  }
  for (Eigen::Index i = 0; i < js.velocity_rad_s.size(); ++i) {
    js.velocity_rad_s[i] += config_.velocity_noise_rad_s * joint_rng_.normal();
  }
  return js;
}

FootForces EncoderModel::measureForces(TimeNs t_ns,
                                       const std::array<Eigen::Vector3d, kNumLegs>& force_body_N) {
  FootForces ff;
  ff.t_ns = t_ns;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    for (int a = 0; a < 3; ++a) {
      ff.force_body_N[l][a] = force_body_N[l][a] + config_.foot_force_noise_N * force_rng_.normal();
    }
  }
  return ff;
}

}  // namespace walkvio::sim
