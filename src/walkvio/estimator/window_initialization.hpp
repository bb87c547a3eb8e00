#pragma once
// Initialization of the window (stereo-inertial, VINS-Fusion's stereo start): the first frame is
// gravity aligned, R_world_body from the mean specific force over the last 0.5 s (zero yaw) or,
// after a reset, p = p_r + v_r (t - t_r) with the restart state's yaw; each further frame's pose
// comes from PnP on the triangulated features (T_world_body = T_world_cam0 T_body_cam0^-1);
// with a full window the gyroscope bias is solved from the visual rotations, the
// preintegrations are re-integrated about it and the velocities are central differences of
// the positions. The math is in initialization.hpp.

#include <deque>
#include <optional>

#include "walkvio/core/types.hpp"
#include "walkvio/estimator/estimator_options.hpp"
#include "walkvio/estimator/estimator_state.hpp"
#include "walkvio/estimator/feature_manager.hpp"
#include "walkvio/estimator/sliding_window.hpp"

namespace walkvio::estimator {

/// The state of the window's first frame at t_img; `restart_from`: the state a reset restarts
/// from (position moved on at its velocity, its yaw and biases kept).
NavState firstFrameState(const std::deque<ImuSample>& imu, TimeNs t_img,
                         const std::optional<EstimatorState>& restart_from);

/// Sets the newest frame's pose by PnP on the features triangulated in earlier frames; false
/// when PnP fails (pose unchanged).
bool alignNewestByPnP(SlidingWindow& window, const FeatureManager& features, double focal_px);

/// Makes the newest frame (state, feet, pixel motion) the only frame of the window, at t_img.
void restartAtNewest(SlidingWindow& window, TimeNs t_img);

/// The window's mean specific force |dv_i| / dt_i is within max_init_accel_deviation of g (no
/// IMU glitch or saturation); logs when not.
bool plausibleSpecificForce(const SlidingWindow& window, const EstimatorOptions& options);

/// Gyroscope bias, re-integration and velocities of the full window; the oldest frame's biases
/// become the bias prior.
void finishInitialization(SlidingWindow& window);

}  // namespace walkvio::estimator
