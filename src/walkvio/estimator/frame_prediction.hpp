#pragma once
// A new window frame from the IMU: the samples from the newest frame's stamp t_i to the new
// stamp t_j are preintegrated (imu/preintegration.hpp, at the newest frame's biases; the end
// samples interpolated to the stamps) and the new frame's state is predicted (world frame,
// g_world = (0, 0, -g), T = t_j - t_i):
//   p_j = p_i + v_i T + 1/2 g_world T^2 + R_i dp
//   v_j = v_i + g_world T + R_i dv
//   R_j = R_i dR

#include <deque>

#include "walkvio/core/types.hpp"
#include "walkvio/estimator/sliding_window.hpp"
#include "walkvio/imu/imu_noise.hpp"

namespace walkvio::estimator {

/// Fills slot newest + 1 (stamp t_img, its preintegration, the predicted state) without moving
/// `newest`, and drops the samples before the one at or before t_img; false when the IMU does
/// not reach t_img (nothing changed).
bool predictNextFrame(std::deque<ImuSample>& imu, SlidingWindow& window, TimeNs t_img,
                      const imu::ImuNoise& noise, double gravity_m_s2);

}  // namespace walkvio::estimator
