#pragma once
// IMU preintegration on the manifold (Forster et al., TRO 2017) with midpoint integration, as in
// VINS-Fusion. Between frames i and j, in the body frame of i:
//   dR_{k+1} = dR_k Exp(w dt),            w   = (g_k + g_{k+1}) / 2 - b_g
//   a        = (dR_k (a_k - b_a) + dR_{k+1} (a_{k+1} - b_a)) / 2
//   dv_{k+1} = dv_k + a dt,   dp_{k+1} = dp_k + dv_k dt + a dt^2 / 2
// so that  R_j = R_i dR,  v_j = v_i + g_w T + R_i dv,  p_j = p_i + v_i T + g_w T^2 / 2 + R_i dp.
//
// Error state (15): [dp 0:3, dtheta 3:6, dv 6:9, db_a 9:12, db_g 12:15]; rotation errors are right
// perturbations dR_true = dR Exp(dtheta). Covariance: P <- F P F^T + G Q G^T per interval with the
// continuous densities discretized over the interval (white: sigma^2 / dt, random walk: sigma^2
// dt). Bias Jacobians J = prod F give the first-order correction for a new bias estimate:
//   dp(b) ~= dp + J_p_ba (b_a - b_a0) + J_p_bg (b_g - b_g0),  dR(b) ~= dR Exp(J_R_bg (b_g - b_g0)).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "walkvio/core/types.hpp"
#include "walkvio/imu/imu_noise.hpp"

namespace walkvio::imu {

/// Offsets of the error-state blocks.
enum StateIndex : int { kP = 0, kR = 3, kV = 6, kBa = 9, kBg = 12 };
using Matrix15d = Eigen::Matrix<double, 15, 15>;

/// Why a sample was refused; the preintegration is unchanged then.
enum class IntegrateStatus { kOk, kNonIncreasingTime, kNonFinite };

class Preintegration {
 public:
  /// Starts at `first` (usually a sample interpolated to frame i's stamp) with the bias
  /// linearization point (b_a, b_g).
  Preintegration(const ImuSample& first, const Eigen::Vector3d& accel_bias,
                 const Eigen::Vector3d& gyro_bias, const ImuNoise& noise);

  /// Integrates from the last sample to `sample`. Refuses (and keeps the state) a sample that is
  /// not later than the last one or has a non-finite value. `gap_s` > 0 says that this piece was
  /// interpolated inside a gap of that length between raw samples (see the header comment).
  IntegrateStatus integrate(const ImuSample& sample, double gap_s = 0.0);

  /// Re-integrates all samples about a new bias linearization point.
  void repropagate(const Eigen::Vector3d& accel_bias, const Eigen::Vector3d& gyro_bias);

  /// True when (b_a, b_g) is farther from the linearization point than the thresholds, i.e. the
  /// first-order correction is no longer trustworthy and repropagate() should be called.
  bool needsRepropagation(const Eigen::Vector3d& accel_bias, const Eigen::Vector3d& gyro_bias,
                          double accel_threshold = 0.1, double gyro_threshold = 0.01) const;

  double deltaTimeS() const { return delta_t_s_; }
  TimeNs startNs() const { return samples_.front().t_ns; }
  TimeNs endNs() const { return samples_.back().t_ns; }
  const Eigen::Vector3d& deltaP() const { return delta_p_; }
  const Eigen::Vector3d& deltaV() const { return delta_v_; }
  const Eigen::Quaterniond& deltaQ() const { return delta_q_; }
  const Matrix15d& jacobian() const { return jacobian_; }
  const Matrix15d& covariance() const { return covariance_; }
  const Eigen::Vector3d& linearizationAccelBias() const { return accel_bias_; }
  const Eigen::Vector3d& linearizationGyroBias() const { return gyro_bias_; }
  const std::vector<ImuSample>& samples() const { return samples_; }
  /// gap_s given for each integrated piece (samples()[k] ends piece k - 1).
  const std::vector<double>& pieceGaps() const { return gaps_s_; }
  const ImuNoise& noise() const { return noise_; }

  /// First-order bias-corrected deltas.
  Eigen::Vector3d correctedDeltaP(const Eigen::Vector3d& accel_bias,
                                  const Eigen::Vector3d& gyro_bias) const;
  Eigen::Vector3d correctedDeltaV(const Eigen::Vector3d& accel_bias,
                                  const Eigen::Vector3d& gyro_bias) const;
  Eigen::Quaterniond correctedDeltaQ(const Eigen::Vector3d& gyro_bias) const;

 private:
  void reset();
  void propagate(const ImuSample& from, const ImuSample& to, double gap_s);

  ImuNoise noise_;
  Eigen::Vector3d accel_bias_;
  Eigen::Vector3d gyro_bias_;
  std::vector<ImuSample> samples_;
  std::vector<double> gaps_s_;  ///< gap_s of each integrated piece, for repropagate()

  double delta_t_s_ = 0.0;
  Eigen::Vector3d delta_p_;
  Eigen::Vector3d delta_v_;
  Eigen::Quaterniond delta_q_;
  Matrix15d jacobian_;
  Matrix15d covariance_;
};

/// Linear interpolation of two samples at t_ns (a.t_ns <= t_ns <= b.t_ns), e.g. to a frame stamp.
ImuSample interpolate(const ImuSample& a, const ImuSample& b, TimeNs t_ns);

}  // namespace walkvio::imu
