// Preintegration to a new window frame and the prediction of its state (see
// frame_prediction.hpp).
#include "walkvio/estimator/frame_prediction.hpp"

#include <memory>

#include "walkvio/imu/preintegration.hpp"

namespace walkvio::estimator {

bool predictNextFrame(std::deque<ImuSample>& imu, SlidingWindow& window, TimeNs t_img,
                      const imu::ImuNoise& noise, double gravity_m_s2) {
  const int s = window.newest + 1;
  const TimeNs t_prev = window.t(window.newest);
  // Samples bracketing t_prev and t_img (imu starts at or before t_prev).
  std::size_t k = 0;
  while (k + 1 < imu.size() && imu[k + 1].t_ns <= t_prev) ++k;
  const ImuSample start = imu[k].t_ns == t_prev || k + 1 >= imu.size()
                              ? ImuSample{t_prev, imu[k].gyro_rad_s, imu[k].accel_m_s2}
                              : imu::interpolate(imu[k], imu[k + 1], t_prev);
  const NavState prev_state = window.frames.nav(window.newest);
  auto pre = std::make_unique<imu::Preintegration>(start, prev_state.accel_bias,
                                                   prev_state.gyro_bias, noise);
  // Each piece is tagged with the raw sample spacing around it, so interpolation across dropped
  // samples does not pass for measured motion.
  const auto spacing = [&imu](std::size_t a) { return nsToSeconds(imu[a + 1].t_ns - imu[a].t_ns); };
  for (++k; k < imu.size() && imu[k].t_ns < t_img; ++k) pre->integrate(imu[k], spacing(k - 1));
  if (k >= imu.size()) return false;
  pre->integrate(imu[k].t_ns == t_img ? imu[k] : imu::interpolate(imu[k - 1], imu[k], t_img),
                 spacing(k - 1));

  const Eigen::Vector3d g_world(0.0, 0.0, -gravity_m_s2);
  const double T = pre->deltaTimeS();
  const Eigen::Matrix3d Ri = prev_state.q_world_body.toRotationMatrix();
  NavState next = prev_state;
  next.p_world_body = prev_state.p_world_body + prev_state.v_world_body * T +
                      0.5 * g_world * T * T + Ri * pre->deltaP();
  next.v_world_body = prev_state.v_world_body + g_world * T + Ri * pre->deltaV();
  next.q_world_body = (prev_state.q_world_body * pre->deltaQ()).normalized();
  window.frames.setNav(s, next);
  window.frames.t_ns[static_cast<std::size_t>(s)] = t_img;
  window.frames.preintegration[static_cast<std::size_t>(s)] = std::move(pre);

  // Keep one sample at or before t_img for the next interval.
  while (imu.size() > 1 && imu[1].t_ns <= t_img) imu.pop_front();
  return true;
}

}  // namespace walkvio::estimator
