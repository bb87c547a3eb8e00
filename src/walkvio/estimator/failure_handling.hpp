#pragma once
// Failure handling of the estimator (VINS-Fusion's failure detection, extended for legged
// robots): after each solve the newest state is checked (finite, biases, speed, position and
// rotation jumps against the previous frame); lost vision (fewer than min_tracked_features
// tracked for lost_frames frames) is a failure, or, with leg factors, the start of the
// leg-inertial fall-back until features return. The output states of the last
// restart_lookback_s + 1 s are kept: a reset restarts the window from the newest state at least
// restart_lookback_s before the failure (world frame, body pose and velocity, biases).

#include <deque>
#include <optional>
#include <string>

#include "walkvio/estimator/estimator_options.hpp"
#include "walkvio/estimator/estimator_state.hpp"
#include "walkvio/estimator/feature_manager.hpp"
#include "walkvio/estimator/sliding_window.hpp"

namespace walkvio::estimator {

class FailureMonitor {
 public:
  FailureMonitor(const FailureOptions& options, bool use_vision);

  /// Checks the window's newest state against `previous` (the state of the frame before it) and
  /// updates the vision-loss bookkeeping; the reason of a failure, nullopt when none.
  std::optional<std::string> detect(const SlidingWindow& window, const FeatureManager& features,
                                    const EstimatorState& previous, bool legs_available);
  /// In the leg-inertial fall-back (vision lost, legs carry the window).
  bool visionLost() const { return vision_lost_since_.has_value(); }

  /// Keeps the output states of the last restart_lookback_s + 1 s for a restart.
  void remember(const EstimatorState& state);
  /// Chooses where to restart after a failure caught at `previous` (restartFrom() then holds it).
  void chooseRestart(const EstimatorState& previous);
  /// The state the next initialization continues from (after a reset, until initialized).
  const std::optional<EstimatorState>& restartFrom() const { return restart_from_; }
  void clearRestart() { restart_from_.reset(); }
  /// Forgets the vision-loss count and the remembered states (window reset).
  void reset();

 private:
  /// Counts frames with too few tracked features; the vision-loss failure, if it is one.
  std::optional<std::string> trackVision(int tracked, TimeNs t_ns, bool legs_available);
  /// The bias, speed and jump checks of `now` against `previous`.
  std::optional<std::string> checkState(const EstimatorState& now,
                                        const EstimatorState& previous) const;
  EstimatorState restartState(const EstimatorState& previous);

  FailureOptions options_;
  bool use_vision_ = true;
  int lost_frames_ = 0;
  std::optional<TimeNs> vision_lost_since_;       ///< set: in the leg-inertial fall-back
  std::deque<EstimatorState> recent_states_;      ///< output states, newest last (remember)
  std::optional<EstimatorState> restart_anchor_;  ///< the state the last reset restarted from
  std::optional<EstimatorState> restart_from_;    ///< last good state after a reset
};

}  // namespace walkvio::estimator
