// Failure detection, the leg-inertial fall-back on lost vision and the choice of the restart
// state (see failure_handling.hpp).
#include "walkvio/estimator/failure_handling.hpp"

#include <cmath>
#include <limits>

#include "walkvio/core/math.hpp"
#include "walkvio/core/log.hpp"

namespace walkvio::estimator {

FailureMonitor::FailureMonitor(const FailureOptions& options, bool use_vision)
    : options_(options), use_vision_(use_vision) {}

std::optional<std::string> FailureMonitor::detect(const SlidingWindow& window,
                                                  const FeatureManager& features,
                                                  const EstimatorState& previous,
                                                  bool legs_available) {
  const EstimatorState now = window.stateOf(window.newest);
  if (!now.T_world_body.translation().allFinite() || !now.v_world_body.allFinite() ||
      !now.accel_bias.allFinite() || !now.gyro_bias.allFinite()) {
    return std::string("non-finite state");
  }
  int tracked = 0;
  for (const auto& [id, track] : features.features()) {
    if (track.depth_m > 0.0 && track.endFrame() == window.newest && !track.failed) ++tracked;
  }
  if (auto lost = trackVision(tracked, now.t_ns, legs_available)) return lost;
  if (!options_.enabled) return std::nullopt;
  return checkState(now, previous);
}

std::optional<std::string> FailureMonitor::trackVision(int tracked, TimeNs t_ns,
                                                       bool legs_available) {
  const FailureOptions& f = options_;
  lost_frames_ = use_vision_ && tracked < f.min_tracked_features ? lost_frames_ + 1 : 0;
  if (lost_frames_ >= f.lost_frames && !vision_lost_since_) {
    const std::string what = "vision lost: fewer than " + std::to_string(f.min_tracked_features) +
                             " tracked features for " + std::to_string(lost_frames_) + " frames";
    if (!f.leg_fallback || !legs_available) {
      if (f.enabled) return what;
    } else {
      vision_lost_since_ = t_ns;
      log::warn("{} at {} ns; continuing on IMU and legs (leg_inertial) until features return",
                what, t_ns);
    }
  } else if (lost_frames_ == 0 && vision_lost_since_) {
    log::warn("vision back at {} ns after {:.2f} s on IMU and legs: {} tracked features; tracking",
              t_ns, nsToSeconds(t_ns - *vision_lost_since_), tracked);
    vision_lost_since_.reset();
  }
  return std::nullopt;
}

std::optional<std::string> FailureMonitor::checkState(const EstimatorState& now,
                                                      const EstimatorState& previous) const {
  const FailureOptions& f = options_;
  if (now.accel_bias.norm() > f.max_accel_bias) {
    return "accelerometer bias " + std::to_string(now.accel_bias.norm()) + " m/s^2 too large";
  }
  if (now.gyro_bias.norm() > f.max_gyro_bias) {
    return "gyroscope bias " + std::to_string(now.gyro_bias.norm()) + " rad/s too large";
  }
  if (now.v_world_body.norm() > f.max_speed_m_s) {
    return "speed " + std::to_string(now.v_world_body.norm()) + " m/s too large";
  }
  const double jump = (now.T_world_body.translation() - previous.T_world_body.translation()).norm();
  if (jump > f.max_position_jump_m) {
    return "position jumped " + std::to_string(jump) + " m between frames";
  }
  const double angle_deg =
      now.T_world_body.quaternion().angularDistance(previous.T_world_body.quaternion()) * 180.0 /
      kPi;
  if (angle_deg > f.max_rotation_jump_deg) {
    return "rotation jumped " + std::to_string(angle_deg) + " deg between frames";
  }
  return std::nullopt;
}

void FailureMonitor::remember(const EstimatorState& state) {
  recent_states_.push_back(state);
  const TimeNs keep = secondsToNs(options_.restart_lookback_s + 1.0);
  while (recent_states_.size() > 1 && state.t_ns - recent_states_.front().t_ns > keep) {
    recent_states_.pop_front();
  }
}

void FailureMonitor::chooseRestart(const EstimatorState& previous) {
  restart_from_ = restartState(previous);
}

EstimatorState FailureMonitor::restartState(const EstimatorState& previous) {
  // The newest state at least restart_lookback_s before the failure and (after a reset) at
  // least as long after the re-initialization: a failure soon after one distrusts the new start
  // too, and goes back to the anchor of the last reset.
  const TimeNs lookback = secondsToNs(options_.restart_lookback_s);
  const TimeNs t_before = previous.t_ns - lookback;
  const TimeNs t_after = recent_states_.empty() || !restart_anchor_
                             ? std::numeric_limits<TimeNs>::min()
                             : recent_states_.front().t_ns + lookback;
  std::optional<EstimatorState> chosen;
  for (const EstimatorState& s : recent_states_) {
    if (s.t_ns <= t_before && s.t_ns >= t_after) chosen = s;
  }
  if (!chosen) {
    chosen = restart_anchor_ ? *restart_anchor_
                             : (recent_states_.empty() ? previous : recent_states_.front());
  }
  restart_anchor_ = chosen;
  return *chosen;
}

void FailureMonitor::reset() {
  lost_frames_ = 0;
  vision_lost_since_.reset();
  recent_states_.clear();
}

}  // namespace walkvio::estimator
