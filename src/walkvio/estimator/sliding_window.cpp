// The sliding window's slots: state read-out, starting, sliding, clearing and the gauge hold
// (see sliding_window.hpp for the frames).
#include "walkvio/estimator/sliding_window.hpp"

#include "walkvio/core/so3.hpp"

namespace walkvio::estimator {

EstimatorState SlidingWindow::stateOf(int slot) const {
  const NavState s = frames.nav(slot);
  EstimatorState out;
  out.t_ns = frames.t_ns[static_cast<std::size_t>(slot)];
  out.T_world_body = Se3(s.q_world_body, s.p_world_body);
  out.v_world_body = s.v_world_body;
  out.accel_bias = s.accel_bias;
  out.gyro_bias = s.gyro_bias;
  return out;
}

std::vector<EstimatorState> SlidingWindow::states() const {
  std::vector<EstimatorState> out;
  for (int i = 0; i <= newest; ++i) out.push_back(stateOf(i));
  return out;
}

CameraPoses SlidingWindow::cameraPoses() const {
  CameraPoses poses;
  const Se3 T_b_c0 = frames.T_body_cam_of(0), T_b_c1 = frames.T_body_cam_of(1);
  for (int i = 0; i <= newest; ++i) {
    poses.T_world_cam0.push_back(frames.T_world_body(i) * T_b_c0);
    poses.T_world_cam1.push_back(frames.T_world_body(i) * T_b_c1);
  }
  return poses;
}

void SlidingWindow::startAt(TimeNs t_ns, const NavState& state) {
  newest = 0;
  frames.setNav(0, state);
  frames.t_ns[0] = t_ns;
  frames.preintegration[0].reset();
}

void SlidingWindow::shiftOutOldest() {
  for (int i = 0; i < newest; ++i) {
    const std::size_t a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(i + 1);
    frames.t_ns[a] = frames.t_ns[b];
    frames.pose[a] = frames.pose[b];
    frames.speed_bias[a] = frames.speed_bias[b];
    frames.preintegration[a] = std::move(frames.preintegration[b]);
    frames.feet[a] = frames.feet[b];
    frames.mean_pixel_motion[a] = frames.mean_pixel_motion[b];
  }
  frames.preintegration[0].reset();
  --newest;
}

void SlidingWindow::mergeNewestIntoSecondNewest() {
  const std::size_t s = static_cast<std::size_t>(newest - 1), n = static_cast<std::size_t>(newest);
  auto& merged = frames.preintegration[s];
  const auto& last = frames.preintegration[n];
  if (merged && last) {
    const auto& samples = last->samples();
    for (std::size_t k = 1; k < samples.size(); ++k) {
      merged->integrate(samples[k], last->pieceGaps()[k - 1]);
    }
  }
  frames.t_ns[s] = frames.t_ns[n];
  frames.pose[s] = frames.pose[n];
  frames.speed_bias[s] = frames.speed_bias[n];
  frames.preintegration[n].reset();
  // The merged interval is in contact only where both halves were.
  FootFrame merged_feet = frames.feet[n];
  for (std::size_t l = 0; l < merged_feet.contact_since_previous.size(); ++l) {
    merged_feet.contact_since_previous[l] =
        merged_feet.contact_since_previous[l] && frames.feet[s].contact_since_previous[l];
  }
  frames.feet[s] = merged_feet;
  frames.mean_pixel_motion[s] = frames.mean_pixel_motion[n];
  --newest;
}

void SlidingWindow::clear() {
  prior.reset();
  newest = -1;
  for (auto& pre : frames.preintegration) pre.reset();
}

void SlidingWindow::holdGauge(const NavState& oldest_before) {
  const NavState oldest_after = frames.nav(0);
  const Eigen::Matrix3d R_diff = so3::rotZ(so3::yaw(oldest_before.q_world_body.toRotationMatrix()) -
                                           so3::yaw(oldest_after.q_world_body.toRotationMatrix()));
  const Eigen::Quaterniond q_diff(R_diff);
  for (int i = 0; i <= newest; ++i) {
    NavState s = frames.nav(i);
    s.p_world_body =
        R_diff * (s.p_world_body - oldest_after.p_world_body) + oldest_before.p_world_body;
    s.q_world_body = (q_diff * s.q_world_body).normalized();
    s.v_world_body = R_diff * s.v_world_body;
    frames.setNav(i, s);
  }
}

}  // namespace walkvio::estimator
