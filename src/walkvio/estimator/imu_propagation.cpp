// IMU-rate propagation of the newest window state (see imu_propagation.hpp).
#include "walkvio/estimator/imu_propagation.hpp"

#include "walkvio/core/so3.hpp"

namespace walkvio::estimator {

void ImuRatePropagator::update(const SlidingWindow& window, const std::deque<ImuSample>& imu,
                               double gravity_m_s2,
                               const std::function<void(const EstimatorState&)>& callback) {
  const Eigen::Vector3d g_world(0.0, 0.0, -gravity_m_s2);
  if (!propagated_ || propagated_->t_ns < window.t(window.newest)) {
    propagated_ = window.stateOf(window.newest);
    last_sample_.reset();
  }
  for (const ImuSample& sample : imu) {
    if (sample.t_ns <= propagated_->t_ns || !last_sample_) {
      last_sample_ = sample;
      continue;
    }
    const ImuSample& a = *last_sample_;
    const double dt = nsToSeconds(sample.t_ns - propagated_->t_ns);
    const Eigen::Matrix3d R0 = propagated_->T_world_body.rotation();
    const Eigen::Vector3d w = 0.5 * (a.gyro_rad_s + sample.gyro_rad_s) - propagated_->gyro_bias;
    const Eigen::Matrix3d R1 = R0 * so3::exp(w * dt);
    const Eigen::Vector3d acc = 0.5 * (R0 * (a.accel_m_s2 - propagated_->accel_bias) +
                                       R1 * (sample.accel_m_s2 - propagated_->accel_bias)) +
                                g_world;
    const Eigen::Vector3d p = propagated_->T_world_body.translation() +
                              propagated_->v_world_body * dt + 0.5 * acc * dt * dt;
    propagated_->v_world_body += acc * dt;
    propagated_->T_world_body = Se3(R1, p);
    propagated_->t_ns = sample.t_ns;
    last_sample_ = sample;
    if (callback) callback(*propagated_);
  }
}

}  // namespace walkvio::estimator
