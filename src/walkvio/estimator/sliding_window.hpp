#pragma once
// The sliding window as one type: the frame states (WindowState: slots 0 .. newest, oldest
// first), the inverse-depth blocks of the landmarks in the last solve, and the marginalization
// prior with the current addresses of its blocks (or, before the first marginalization, the
// bias prior the first window is held to).
//
// Frames: T_world_body per slot, T_body_cam per camera; the world frame is gravity aligned,
// g_world = (0, 0, -g). Sliding moves slot i+1 into slot i (the oldest frame leaves) or merges
// the newest frame into the second newest (the newest interval's IMU samples are integrated on
// top of the second newest's preintegration, so it spans both intervals).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "walkvio/estimator/estimator_state.hpp"
#include "walkvio/estimator/factors/marginalization.hpp"
#include "walkvio/estimator/feature_manager.hpp"
#include "walkvio/estimator/window_state.hpp"

namespace walkvio::estimator {

/// IMU intervals longer than this carry no useful constraint (no IMU factor is made).
constexpr double kMaxPreintegrationS = 10.0;

/// The inverse depths lambda = 1 / depth (anchor's left camera) solved in the last optimization;
/// ids[f] is the feature of inverse_depth[f]. The addresses must stay put during a solve.
struct LandmarkBlocks {
  std::vector<std::array<double, 1>> inverse_depth;
  std::vector<std::uint64_t> ids;
};

/// What the window's past left behind: the marginalization prior on the current blocks, or,
/// before any, the biases of the first window's oldest frame (held with a BiasPriorFactor).
struct WindowPrior {
  std::shared_ptr<const MarginalizationPrior> prior;
  std::vector<double*> blocks;  ///< current addresses of the prior's blocks
  Eigen::Vector3d bias_accel = Eigen::Vector3d::Zero();
  Eigen::Vector3d bias_gyro = Eigen::Vector3d::Zero();
  void reset() {
    prior.reset();
    blocks.clear();
  }
};

class SlidingWindow {
 public:
  explicit SlidingWindow(int window_size) : frames(window_size) {}

  bool empty() const { return newest < 0; }
  TimeNs t(int slot) const { return frames.t_ns[static_cast<std::size_t>(slot)]; }
  double* pose(int slot) { return frames.pose[static_cast<std::size_t>(slot)].data(); }
  double* speedBias(int slot) { return frames.speed_bias[static_cast<std::size_t>(slot)].data(); }
  FootFrame& feet(int slot) { return frames.feet[static_cast<std::size_t>(slot)]; }

  EstimatorState stateOf(int slot) const;
  /// States of slots 0 .. newest.
  std::vector<EstimatorState> states() const;
  /// T_world_cam0 / T_world_cam1 of slots 0 .. newest.
  CameraPoses cameraPoses() const;

  /// Makes `state` at t_ns the only frame (slot 0, no preintegration).
  void startAt(TimeNs t_ns, const NavState& state);
  /// Moves slot i + 1 into slot i for i < newest (the oldest frame leaves).
  void shiftOutOldest();
  /// Merges the newest frame into the second newest: its state replaces it, the preintegrations
  /// are concatenated and the contact intervals intersected.
  void mergeNewestIntoSecondNewest();
  /// Empties the window (no frame, no prior); the bias prior is kept.
  void clear();

  /// Yaw about gravity and position are unobservable: rotates and shifts the whole window so the
  /// oldest frame keeps its yaw and position of `oldest_before` (as VINS-Fusion does).
  void holdGauge(const NavState& oldest_before);

  WindowState frames;
  int newest = -1;  ///< slot of the newest frame; -1: empty window
  LandmarkBlocks landmarks;
  WindowPrior prior;
};

}  // namespace walkvio::estimator
