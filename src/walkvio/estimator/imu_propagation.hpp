#pragma once
// IMU-rate output: the newest optimized window state propagated through every later IMU sample
// (midpoint rule, world frame, g_world = (0, 0, -g), biases held):
//   R_1 = R_0 Exp((w_0 + w_1) / 2 - b_g) dt)
//   a   = (R_0 (f_0 - b_a) + R_1 (f_1 - b_a)) / 2 + g_world
//   p_1 = p_0 + v_0 dt + 1/2 a dt^2,   v_1 = v_0 + a dt
// It restarts from the window whenever a newer frame has been optimized.

#include <deque>
#include <functional>
#include <optional>

#include "walkvio/core/types.hpp"
#include "walkvio/estimator/estimator_state.hpp"
#include "walkvio/estimator/sliding_window.hpp"

namespace walkvio::estimator {

class ImuRatePropagator {
 public:
  /// Propagates through the samples after the propagated state, calling `callback` (if set)
  /// with the state at each of them.
  void update(const SlidingWindow& window, const std::deque<ImuSample>& imu, double gravity_m_s2,
              const std::function<void(const EstimatorState&)>& callback);
  void reset() { propagated_.reset(); }

 private:
  std::optional<EstimatorState> propagated_;
  std::optional<ImuSample> last_sample_;
};

}  // namespace walkvio::estimator
