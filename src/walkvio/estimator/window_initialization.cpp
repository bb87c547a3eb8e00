// Initialization of the window: first-frame state, PnP poses, the specific-force check and the
// gyroscope bias and velocities of the full window (see window_initialization.hpp).
#include "walkvio/estimator/window_initialization.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "walkvio/core/log.hpp"
#include "walkvio/core/so3.hpp"
#include "walkvio/estimator/initialization.hpp"

namespace walkvio::estimator {

NavState firstFrameState(const std::deque<ImuSample>& imu, TimeNs t_img,
                         const std::optional<EstimatorState>& restart_from) {
  NavState s;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const ImuSample& sample : imu) {
    if (sample.t_ns <= t_img && sample.t_ns >= t_img - 500'000'000) {
      sum += sample.accel_m_s2;
      ++n;
    }
  }
  s.q_world_body = gravityAlignedRotation(n > 0 ? Eigen::Vector3d(sum / n) : imu.front().accel_m_s2);
  if (restart_from) {
    // Pose continuity after a reset: p = p_r + v_r (t - t_r), the yaw of the restart state, roll
    // and pitch from gravity (a diverged state may have lost them).
    const double dt = nsToSeconds(t_img - restart_from->t_ns);
    s.p_world_body =
        restart_from->T_world_body.translation() + restart_from->v_world_body * std::max(0.0, dt);
    const double yaw = so3::yaw(restart_from->T_world_body.rotation());
    s.q_world_body =
        (Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * s.q_world_body)
            .normalized();
    s.accel_bias = restart_from->accel_bias;
    s.gyro_bias = restart_from->gyro_bias;
  }
  return s;
}

bool alignNewestByPnP(SlidingWindow& window, const FeatureManager& features, double focal_px) {
  const int s = window.newest;
  const CameraPoses poses = window.cameraPoses();
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> xy;
  for (const auto& [id, track] : features.features()) {
    if (track.depth_m <= 0.0 || track.anchor_frame >= s || track.endFrame() != s) continue;
    points.push_back(poses.T_world_cam0[static_cast<std::size_t>(track.anchor_frame)] *
                     (track.observations.front().x_left * track.depth_m));
    xy.push_back(track.observations.back().x_left.head<2>());
  }
  const auto T_world_cam =
      solvePnP(points, xy, poses.T_world_cam0[static_cast<std::size_t>(s)], focal_px);
  if (!T_world_cam) return false;
  NavState state = window.frames.nav(s);
  const Se3 T_world_body = *T_world_cam * window.frames.T_body_cam_of(0).inverse();
  state.p_world_body = T_world_body.translation();
  state.q_world_body = T_world_body.quaternion();
  window.frames.setNav(s, state);
  return true;
}

void restartAtNewest(SlidingWindow& window, TimeNs t_img) {
  const NavState keep = window.frames.nav(window.newest);
  const auto n = static_cast<std::size_t>(window.newest);
  window.frames.feet[0] = window.frames.feet[n];
  window.frames.mean_pixel_motion[0] = window.frames.mean_pixel_motion[n];
  window.startAt(t_img, keep);
}

bool plausibleSpecificForce(const SlidingWindow& window, const EstimatorOptions& options) {
  // Mean over the window's intervals of |dv_i| / dt_i, the specific force's magnitude: walking
  // leaves it near g; an IMU glitch or saturation does not, and would corrupt the start.
  double sum = 0.0;
  for (int i = 1; i <= window.newest; ++i) {
    const auto& pre = *window.frames.preintegration[static_cast<std::size_t>(i)];
    sum += pre.deltaV().norm() / std::max(pre.deltaTimeS(), 1e-9);
  }
  const double mean = sum / std::max(1, window.newest);
  if (std::abs(mean - options.gravity_m_s2) <= options.failure.max_init_accel_deviation) {
    return true;
  }
  log::warn("initialization at {} ns deferred: mean specific force {:.2f} m/s^2 is not gravity",
            window.t(0), mean);
  return false;
}

void finishInitialization(SlidingWindow& window) {
  WindowState& w = window.frames;
  const int newest = window.newest;
  // Gyroscope bias from the visual rotations, then re-integrate about it.
  const Eigen::Vector3d dbg = solveGyroBiasCorrection(w, newest);
  for (int i = 0; i <= newest; ++i) {
    NavState s = w.nav(i);
    s.gyro_bias += dbg;
    w.setNav(i, s);
  }
  for (int i = 1; i <= newest; ++i) {
    const NavState prev = w.nav(i - 1);
    w.preintegration[static_cast<std::size_t>(i)]->repropagate(prev.accel_bias, prev.gyro_bias);
  }
  // Velocities from the PnP positions (central differences, one-sided at the ends).
  for (int i = 0; i <= newest; ++i) {
    const int a = std::max(0, i - 1), b = std::min(newest, i + 1);
    const double dt = nsToSeconds(window.t(b) - window.t(a));
    NavState s = w.nav(i);
    s.v_world_body = (w.nav(b).p_world_body - w.nav(a).p_world_body) / dt;
    w.setNav(i, s);
  }
  window.prior.bias_accel = w.nav(0).accel_bias;
  window.prior.bias_gyro = w.nav(0).gyro_bias;
  log::info("initialized at {} ns: gyro bias ({:.4f}, {:.4f}, {:.4f}) rad/s", window.t(0),
            w.nav(0).gyro_bias.x(), w.nav(0).gyro_bias.y(), w.nav(0).gyro_bias.z());
}

}  // namespace walkvio::estimator
