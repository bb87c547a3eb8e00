#include "walkvio/imu/preintegration.hpp"

#include <algorithm>
#include <cmath>

#include "walkvio/core/so3.hpp"

namespace walkvio::imu {

namespace {

/// Noise input matrix G of the midpoint step for the inputs [n_a, n_g, n_ba, n_bg].
inline Eigen::Matrix<double, 15, 12> noiseInputMatrix(const Eigen::Matrix3d& R0,
                                                      const Eigen::Matrix3d& R1,
                                                      const Eigen::Vector3d& a1,
                                                      const Eigen::Matrix3d& Jr_dt, double dt,
                                                      double half_dt2) {
  using so3::hat;
  Eigen::Matrix<double, 15, 12> G = Eigen::Matrix<double, 15, 12>::Zero();
  const Eigen::Matrix3d dacc_dna = 0.5 * (R0 + R1);
  const Eigen::Matrix3d dacc_dng = -0.5 * R1 * hat(a1) * Jr_dt;
  G.block<3, 3>(kP, 0) = half_dt2 * dacc_dna;
  G.block<3, 3>(kP, 3) = half_dt2 * dacc_dng;
  G.block<3, 3>(kR, 3) = Jr_dt;
  G.block<3, 3>(kV, 0) = dt * dacc_dna;
  G.block<3, 3>(kV, 3) = dt * dacc_dng;
  G.block<3, 3>(kBa, 6) = Eigen::Matrix3d::Identity();
  G.block<3, 3>(kBg, 9) = Eigen::Matrix3d::Identity();
  return G;
}

/// Discrete noise variances [sa2 x3, sg2 x3, sba2 x3, sbg2 x3] of one interval; sa2 also returned.
inline Eigen::Matrix<double, 12, 1> noiseDiagonal(const ImuNoise& noise, double dt, double gap_s,
                                                  double& sa2) {
  Eigen::Matrix<double, 12, 1> q_diag;
  sa2 = noise.accel_noise_density * noise.accel_noise_density / dt;
  double sg2 = noise.gyro_noise_density * noise.gyro_noise_density / dt;
  const double gap = std::max(gap_s, dt);
  if (gap > noise.max_sample_gap_s) {
    // Inside a gap the interpolated motion is a guess, off by an unknown mean error.
    sa2 = std::max(sa2, noise.gap_accel_sigma * noise.gap_accel_sigma * gap / dt);
    sg2 = std::max(sg2, noise.gap_gyro_sigma * noise.gap_gyro_sigma * gap / dt);
  }
  const double sba2 = noise.accel_random_walk * noise.accel_random_walk * dt;
  const double sbg2 = noise.gyro_random_walk * noise.gyro_random_walk * dt;
  q_diag << sa2, sa2, sa2, sg2, sg2, sg2, sba2, sba2, sba2, sbg2, sbg2, sbg2;
  return q_diag;
}

}  // namespace

Preintegration::Preintegration(const ImuSample& first, const Eigen::Vector3d& accel_bias,
                               const Eigen::Vector3d& gyro_bias, const ImuNoise& noise)
    : noise_(noise), accel_bias_(accel_bias), gyro_bias_(gyro_bias), samples_{first} {
  reset();
}

void Preintegration::reset() {
  delta_t_s_ = 0.0;
  delta_p_.setZero();
  delta_v_.setZero();
  delta_q_.setIdentity();
  jacobian_.setIdentity();
  covariance_.setZero();
}

IntegrateStatus Preintegration::integrate(const ImuSample& sample, double gap_s) {
  if (!sample.gyro_rad_s.allFinite() || !sample.accel_m_s2.allFinite()) {
    return IntegrateStatus::kNonFinite;
  }
  if (sample.t_ns <= samples_.back().t_ns) return IntegrateStatus::kNonIncreasingTime;
  propagate(samples_.back(), sample, gap_s);
  samples_.push_back(sample);
  gaps_s_.push_back(gap_s);
  return IntegrateStatus::kOk;
}

void Preintegration::repropagate(const Eigen::Vector3d& accel_bias,
                                 const Eigen::Vector3d& gyro_bias) {
  accel_bias_ = accel_bias;
  gyro_bias_ = gyro_bias;
  reset();
  for (std::size_t k = 1; k < samples_.size(); ++k) {
    propagate(samples_[k - 1], samples_[k], gaps_s_[k - 1]);
  }
}

bool Preintegration::needsRepropagation(const Eigen::Vector3d& accel_bias,
                                        const Eigen::Vector3d& gyro_bias, double accel_threshold,
                                        double gyro_threshold) const {
  return (accel_bias - accel_bias_).norm() > accel_threshold ||
         (gyro_bias - gyro_bias_).norm() > gyro_threshold;
}

void Preintegration::propagate(const ImuSample& from, const ImuSample& to, double gap_s) {
  using so3::hat;
  const double dt = nsToSeconds(to.t_ns - from.t_ns);
  const Eigen::Vector3d a0 = from.accel_m_s2 - accel_bias_;
  const Eigen::Vector3d a1 = to.accel_m_s2 - accel_bias_;
  const Eigen::Vector3d w = 0.5 * (from.gyro_rad_s + to.gyro_rad_s) - gyro_bias_;

  const Eigen::Matrix3d R0 = delta_q_.toRotationMatrix();
  const Eigen::Quaterniond q1 = (delta_q_ * so3::expQuat(w * dt)).normalized();
  const Eigen::Matrix3d R1 = q1.toRotationMatrix();
  const Eigen::Vector3d acc = 0.5 * (R0 * a0 + R1 * a1);

  // Linearization: dtheta' = A dtheta + B db_g, A = Exp(w dt)^T, B = -J_r(w dt) dt.
  const Eigen::Matrix3d A = so3::exp(w * dt).transpose();
  const Eigen::Matrix3d Jr_dt = so3::rightJacobian(w * dt) * dt;
  const Eigen::Matrix3d B = -Jr_dt;
  // Sensitivity of the averaged acceleration to the error states.
  const Eigen::Matrix3d dacc_dtheta = -0.5 * (R0 * hat(a0) + R1 * hat(a1) * A);
  const Eigen::Matrix3d dacc_dba = -0.5 * (R0 + R1);
  const Eigen::Matrix3d dacc_dbg = -0.5 * R1 * hat(a1) * B;
  const double half_dt2 = 0.5 * dt * dt;

  Matrix15d F = Matrix15d::Identity();
  F.block<3, 3>(kP, kR) = half_dt2 * dacc_dtheta;
  F.block<3, 3>(kP, kV) = Eigen::Matrix3d::Identity() * dt;
  F.block<3, 3>(kP, kBa) = half_dt2 * dacc_dba;
  F.block<3, 3>(kP, kBg) = half_dt2 * dacc_dbg;
  F.block<3, 3>(kR, kR) = A;
  F.block<3, 3>(kR, kBg) = B;
  F.block<3, 3>(kV, kR) = dt * dacc_dtheta;
  F.block<3, 3>(kV, kBa) = dt * dacc_dba;
  F.block<3, 3>(kV, kBg) = dt * dacc_dbg;

  // Noise inputs [n_a, n_g, n_ba, n_bg] over the interval.
  const Eigen::Matrix<double, 15, 12> G = noiseInputMatrix(R0, R1, a1, Jr_dt, dt, half_dt2);
  double sa2 = 0.0;
  const Eigen::Matrix<double, 12, 1> q_diag = noiseDiagonal(noise_, dt, gap_s, sa2);

  jacobian_ = F * jacobian_;
  covariance_ = F * covariance_ * F.transpose() + G * q_diag.asDiagonal() * G.transpose();
  // The midpoint rule's G leaves position and velocity noise fully correlated within one
  // interval (variance dt^3/4 vs the exact dt^3/3 of integrated white noise): add the missing
  // dt^3/12 so that a preintegration of a single interval (e.g. across a gap) stays invertible.
  covariance_.block<3, 3>(kP, kP) += (sa2 * dt * dt * dt * dt / 12.0) * Eigen::Matrix3d::Identity();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval();

  delta_p_ += delta_v_ * dt + half_dt2 * acc;
  delta_v_ += acc * dt;
  delta_q_ = q1;
  delta_t_s_ += dt;
}

Eigen::Vector3d Preintegration::correctedDeltaP(const Eigen::Vector3d& accel_bias,
                                                const Eigen::Vector3d& gyro_bias) const {
  return delta_p_ + jacobian_.block<3, 3>(kP, kBa) * (accel_bias - accel_bias_) +
         jacobian_.block<3, 3>(kP, kBg) * (gyro_bias - gyro_bias_);
}

Eigen::Vector3d Preintegration::correctedDeltaV(const Eigen::Vector3d& accel_bias,
                                                const Eigen::Vector3d& gyro_bias) const {
  return delta_v_ + jacobian_.block<3, 3>(kV, kBa) * (accel_bias - accel_bias_) +
         jacobian_.block<3, 3>(kV, kBg) * (gyro_bias - gyro_bias_);
}

Eigen::Quaterniond Preintegration::correctedDeltaQ(const Eigen::Vector3d& gyro_bias) const {
  return (delta_q_ * so3::expQuat(jacobian_.block<3, 3>(kR, kBg) * (gyro_bias - gyro_bias_)))
      .normalized();
}

ImuSample interpolate(const ImuSample& a, const ImuSample& b, TimeNs t_ns) {
  ImuSample s;
  s.t_ns = t_ns;
  const double span = static_cast<double>(b.t_ns - a.t_ns);
  const double alpha = span > 0.0 ? static_cast<double>(t_ns - a.t_ns) / span : 0.0;
  s.gyro_rad_s = (1.0 - alpha) * a.gyro_rad_s + alpha * b.gyro_rad_s;
  s.accel_m_s2 = (1.0 - alpha) * a.accel_m_s2 + alpha * b.accel_m_s2;
  return s;
}

}  // namespace walkvio::imu
