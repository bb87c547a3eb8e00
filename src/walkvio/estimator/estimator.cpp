#include "walkvio/estimator/estimator.hpp"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "walkvio/core/log.hpp"
#include "walkvio/core/so3.hpp"
#include "walkvio/core/stopwatch.hpp"
#include "walkvio/estimator/factors/bias_prior_factor.hpp"
#include "walkvio/estimator/factors/imu_factor.hpp"
#include "walkvio/estimator/factors/reprojection_factor.hpp"
#include "walkvio/estimator/initialization.hpp"
#include "walkvio/estimator/window_solver.hpp"

namespace walkvio::estimator {

std::string toString(EstimatorStatus status) {
  switch (status) {
    case EstimatorStatus::kInitializing:
      return "initializing";
    case EstimatorStatus::kTracking:
      return "tracking";
    case EstimatorStatus::kReset:
      return "reset";
    case EstimatorStatus::kLegInertial:
      return "leg_inertial";
  }
  return "unknown";
}

namespace {

constexpr double kMaxPreintegrationS = 10.0;  // longer IMU intervals carry no useful constraint

/// Adds the summary's tried and accepted steps (iteration 0 is the starting point) to result.
void countSteps(const WindowSolverSummary& summary, FrameResult& result) {
  // Iterations as Ceres counts them: the start point and every step tried.
  result.solver_iterations += 1 + summary.tried_steps;
  result.solver_tried_steps += summary.tried_steps;
  result.solver_accepted_steps += summary.accepted_steps;
}

FeatureObservationPair makePair(const FeatureFrameObservation& anchor,
                                const FeatureFrameObservation& obs, bool right,
                                const Eigen::Matrix2d& sqrt_info) {
  FeatureObservationPair pair;
  pair.x_i = anchor.x_left;
  pair.velocity_i = anchor.velocity_left;
  pair.td_i_s = anchor.td_s;
  pair.x_j = right ? obs.x_right : obs.x_left;
  pair.velocity_j = right ? obs.velocity_right : obs.velocity_left;
  pair.td_j_s = obs.td_s;
  pair.sqrt_information = sqrt_info;
  return pair;
}

/// The window blocks an observation's reprojection factor can touch.
struct ReprojectionBlocks {
  double* pose_anchor;
  double* pose_observing;
  double* T_body_cam0;
  double* T_body_cam1;
  double* inverse_depth;
  double* td;
};

/// The reprojection factor of one observation of a track and its blocks, in the factor's order;
/// `robust`: under the reprojection Huber loss (the stereo block has its kernels inside).
struct ReprojectionTerm {
  std::unique_ptr<ceres::CostFunction> cost;
  bool robust = true;
  std::array<double*, 6> blocks{};
  int num_blocks = 0;
};

/// Observation `obs` of a track anchored at `anchor`; `in_anchor_frame` when both are the same
/// frame, which gives a factor only for a stereo observation (left-right).
std::optional<ReprojectionTerm> reprojectionTerm(const FeatureFrameObservation& anchor,
                                                 const FeatureFrameObservation& obs,
                                                 bool in_anchor_frame,
                                                 const Eigen::Matrix2d& sqrt_info,
                                                 double huber_delta, const ReprojectionBlocks& b) {
  ReprojectionTerm term;
  if (!in_anchor_frame && obs.stereo) {
    term.cost = std::make_unique<ReprojectionTwoFrameStereoFactor>(
        makePair(anchor, obs, false, sqrt_info), makePair(anchor, obs, true, sqrt_info),
        huber_delta);
    term.robust = false;
    term.blocks = {b.pose_anchor, b.pose_observing, b.T_body_cam0,
                   b.T_body_cam1, b.inverse_depth,  b.td};
    term.num_blocks = 6;
  } else if (!in_anchor_frame) {
    term.cost =
        std::make_unique<ReprojectionTwoFrameOneCamFactor>(makePair(anchor, obs, false, sqrt_info));
    term.blocks = {b.pose_anchor, b.pose_observing, b.T_body_cam0, b.inverse_depth, b.td};
    term.num_blocks = 5;
  } else if (obs.stereo) {
    term.cost =
        std::make_unique<ReprojectionOneFrameTwoCamFactor>(makePair(anchor, obs, true, sqrt_info));
    term.blocks = {b.T_body_cam0, b.T_body_cam1, b.inverse_depth, b.td};
    term.num_blocks = 4;
  } else {
    return std::nullopt;
  }
  return term;
}

imu::ImuNoise inflated(const imu::ImuNoise& noise, double accel_inflation, double gyro_inflation) {
  imu::ImuNoise out = noise;
  out.accel_noise_density *= accel_inflation;
  out.accel_random_walk *= accel_inflation;
  out.gyro_noise_density *= gyro_inflation;
  out.gyro_random_walk *= gyro_inflation;
  return out;
}

}  // namespace

Estimator::Estimator(const EstimatorOptions& options)
    : options_(options),
      window_(options.window_size),
      reprojection_loss_(std::make_unique<ceres::HuberLoss>(options.solver.reprojection_huber_px)),
      preintegration_noise_(inflated(options.imu_noise, options.accel_noise_inflation,
                                     options.gyro_noise_inflation)) {
  poseToParameters(options_.T_body_cam0, window_.T_body_cam[0].data());
  poseToParameters(options_.T_body_cam1, window_.T_body_cam[1].data());
  window_.td[0] = options_.td_s;
  updateLegWeight();
}

Estimator::~Estimator() = default;

void Estimator::setFrameCallback(std::function<void(const FrameResult&)> callback) {
  frame_callback_ = std::move(callback);
}

void Estimator::setImuRateCallback(std::function<void(const EstimatorState&)> callback) {
  imu_rate_callback_ = std::move(callback);
}

void Estimator::addImu(const ImuSample& sample) {
  if (!sample.gyro_rad_s.allFinite() || !sample.accel_m_s2.allFinite()) {
    log::warn("IMU sample at {} ns is not finite: dropped", sample.t_ns);
    return;
  }
  if (!imu_.empty() && sample.t_ns <= imu_.back().t_ns) {
    log::warn("IMU sample at {} ns is not after the previous one ({} ns): dropped", sample.t_ns,
              imu_.back().t_ns);
    return;
  }
  if (!imu_.empty() && sample.t_ns - imu_.back().t_ns > 100'000'000) {
    log::warn("IMU gap of {:.3f} s before {} ns: interpolating across it",
              nsToSeconds(sample.t_ns - imu_.back().t_ns), sample.t_ns);
  }
  imu_.push_back(sample);
  processQueuedFrames();
  updatePropagation();
}

void Estimator::addFrame(const vision::FrameFeatures& frame) {
  if (frame.status == vision::FrameStatus::kOk) {
    if (unusable_images_ > 0) {
      log::warn("frame at {} ns: images usable again after {} refused frame(s) ({:.2f} s)",
                frame.t_ns, unusable_images_, nsToSeconds(frame.t_ns - *unusable_since_));
      unusable_images_ = 0;
    }
    frame_queue_.push_back(frame);
  } else if (frame.status == vision::FrameStatus::kStampNotIncreasing || !options_.use_imu) {
    reportNotProcessed(frame.t_ns, "skipped: " + vision::toString(frame.status));
    return;
  } else {
    // A refused image (missing, frozen, wrong size) still clocks the window: a frame without
    // features, carried by the IMU (and the legs), so a blackout leaves no hole in the window.
    if (unusable_images_++ == 0) {
      unusable_since_ = frame.t_ns;
      log::warn("frame at {} ns: image not usable ({}); frames go on without features", frame.t_ns,
                vision::toString(frame.status));
    }
    frame_queue_.push_back(vision::FrameFeatures::blind(frame.t_ns));
  }
  processQueuedFrames();
}

void Estimator::flush() {
  processQueuedFrames();
  for (const auto& frame : frame_queue_) reportDropped(frame, "no IMU data after it");
  frame_queue_.clear();
}

void Estimator::reportDropped(const vision::FrameFeatures& frame, const std::string& why) {
  reportNotProcessed(frame.t_ns, "dropped: " + why);
}

void Estimator::reportNotProcessed(TimeNs t_ns, const std::string& what) {
  log::warn("frame at {} ns {}", t_ns, what);
  FrameResult result;
  result.t_ns = t_ns;
  result.status = initialized_ ? EstimatorStatus::kTracking : EstimatorStatus::kInitializing;
  result.message = "frame " + what;
  if (frame_callback_) frame_callback_(result);
}

void Estimator::processQueuedFrames() {
  while (!frame_queue_.empty() && !imu_.empty()) {
    const TimeNs t_img = frame_queue_.front().t_ns + secondsToNs(window_.td[0]);
    if (imu_.back().t_ns < t_img || waitingForLegData(t_img)) return;
    const vision::FrameFeatures frame = std::move(frame_queue_.front());
    frame_queue_.pop_front();
    if (newest_ >= 0 && t_img <= window_.t_ns[static_cast<std::size_t>(newest_)]) {
      reportDropped(frame, "not after the previous frame");
      continue;
    }
    if (imu_.front().t_ns > t_img) {
      reportDropped(frame, "no IMU data before it");
      continue;
    }
    const Stopwatch estimator_time;
    FrameResult result = processFrame(frame, t_img);
    result.estimator_ms = estimator_time.elapsedMs();
    if (frame_callback_) frame_callback_(result);
  }
}

bool Estimator::integrateTo(TimeNs t_img) {
  const int s = newest_ + 1;
  const std::size_t prev = static_cast<std::size_t>(newest_);
  const TimeNs t_prev = window_.t_ns[prev];
  // Samples bracketing t_prev and t_img (imu_ starts at or before t_prev).
  std::size_t k = 0;
  while (k + 1 < imu_.size() && imu_[k + 1].t_ns <= t_prev) ++k;
  const ImuSample start = imu_[k].t_ns == t_prev || k + 1 >= imu_.size()
                              ? ImuSample{t_prev, imu_[k].gyro_rad_s, imu_[k].accel_m_s2}
                              : imu::interpolate(imu_[k], imu_[k + 1], t_prev);
  const NavState prev_state = window_.nav(newest_);
  auto pre = std::make_unique<imu::Preintegration>(start, prev_state.accel_bias,
                                                   prev_state.gyro_bias, preintegration_noise_);
  // Each piece is tagged with the raw sample spacing around it, so interpolation across dropped
  // samples does not pass for measured motion.
  const auto spacing = [this](std::size_t a) {
    return nsToSeconds(imu_[a + 1].t_ns - imu_[a].t_ns);
  };
  for (++k; k < imu_.size() && imu_[k].t_ns < t_img; ++k) pre->integrate(imu_[k], spacing(k - 1));
  if (k >= imu_.size()) return false;
  pre->integrate(imu_[k].t_ns == t_img ? imu_[k] : imu::interpolate(imu_[k - 1], imu_[k], t_img),
                 spacing(k - 1));

  // Predict the new frame from the previous one: R_j = R_i dR, v_j = v_i + g T + R_i dv, ...
  const Eigen::Vector3d g_world(0.0, 0.0, -options_.gravity_m_s2);
  const double T = pre->deltaTimeS();
  const Eigen::Matrix3d Ri = prev_state.q_world_body.toRotationMatrix();
  NavState next = prev_state;
  next.p_world_body = prev_state.p_world_body + prev_state.v_world_body * T +
                      0.5 * g_world * T * T + Ri * pre->deltaP();
  next.v_world_body = prev_state.v_world_body + g_world * T + Ri * pre->deltaV();
  next.q_world_body = (prev_state.q_world_body * pre->deltaQ()).normalized();
  window_.setNav(s, next);
  window_.t_ns[static_cast<std::size_t>(s)] = t_img;
  window_.preintegration[static_cast<std::size_t>(s)] = std::move(pre);

  // Keep one sample at or before t_img for the next interval.
  while (imu_.size() > 1 && imu_[1].t_ns <= t_img) imu_.pop_front();
  return true;
}

void Estimator::initializeFirstFrame(TimeNs t_img) {
  NavState s;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const ImuSample& sample : imu_) {
    if (sample.t_ns <= t_img && sample.t_ns >= t_img - 500'000'000) {
      sum += sample.accel_m_s2;
      ++n;
    }
  }
  s.q_world_body =
      gravityAlignedRotation(n > 0 ? Eigen::Vector3d(sum / n) : imu_.front().accel_m_s2);
  if (restart_from_) {
    // Pose continuity after a reset: p = p_r + v_r (t - t_r), the yaw of the restart state, roll
    // and pitch from gravity (a diverged state may have lost them).
    const double dt = nsToSeconds(t_img - restart_from_->t_ns);
    s.p_world_body =
        restart_from_->T_world_body.translation() + restart_from_->v_world_body * std::max(0.0, dt);
    const double yaw = so3::yaw(restart_from_->T_world_body.rotation());
    s.q_world_body =
        (Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * s.q_world_body)
            .normalized();
    s.accel_bias = restart_from_->accel_bias;
    s.gyro_bias = restart_from_->gyro_bias;
  }
  newest_ = 0;
  window_.setNav(0, s);
  window_.t_ns[0] = t_img;
  window_.preintegration[0].reset();
  while (imu_.size() > 1 && imu_[1].t_ns <= t_img) imu_.pop_front();
}

CameraPoses Estimator::cameraPoses() const {
  CameraPoses poses;
  const Se3 T_b_c0 = window_.T_body_cam_of(0), T_b_c1 = window_.T_body_cam_of(1);
  for (int i = 0; i <= newest_; ++i) {
    poses.T_world_cam0.push_back(window_.T_world_body(i) * T_b_c0);
    poses.T_world_cam1.push_back(window_.T_world_body(i) * T_b_c1);
  }
  return poses;
}

std::vector<EstimatorState> Estimator::windowStates() const {
  std::vector<EstimatorState> states;
  for (int i = 0; i <= newest_; ++i) states.push_back(stateOf(i));
  return states;
}

EstimatorState Estimator::stateOf(int slot) const {
  const NavState s = window_.nav(slot);
  EstimatorState out;
  out.t_ns = window_.t_ns[static_cast<std::size_t>(slot)];
  out.T_world_body = Se3(s.q_world_body, s.p_world_body);
  out.v_world_body = s.v_world_body;
  out.accel_bias = s.accel_bias;
  out.gyro_bias = s.gyro_bias;
  return out;
}

bool Estimator::initializeWithPnP() {
  const int s = newest_;
  const CameraPoses poses = cameraPoses();
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> xy;
  for (const auto& [id, track] : features_.features()) {
    if (track.depth_m <= 0.0 || track.anchor_frame >= s || track.endFrame() != s) continue;
    points.push_back(poses.T_world_cam0[static_cast<std::size_t>(track.anchor_frame)] *
                     (track.observations.front().x_left * track.depth_m));
    xy.push_back(track.observations.back().x_left.head<2>());
  }
  const auto T_world_cam = solvePnP(points, xy, poses.T_world_cam0[static_cast<std::size_t>(s)],
                                    options_.focal_length_px);
  if (!T_world_cam) return false;
  NavState state = window_.nav(s);
  const Se3 T_world_body = *T_world_cam * window_.T_body_cam_of(0).inverse();
  state.p_world_body = T_world_body.translation();
  state.q_world_body = T_world_body.quaternion();
  window_.setNav(s, state);
  return true;
}

void Estimator::restartInitialization(const vision::FrameFeatures& frame, TimeNs t_img) {
  const NavState keep = window_.nav(newest_);
  features_.clear();
  window_.feet[0] = window_.feet[static_cast<std::size_t>(newest_)];
  window_.mean_pixel_motion[0] = window_.mean_pixel_motion[static_cast<std::size_t>(newest_)];
  newest_ = 0;
  window_.setNav(0, keep);
  window_.t_ns[0] = t_img;
  window_.preintegration[0].reset();
  features_.addFrame(0, frame, window_.td[0], options_.focal_length_px, 0.0, 0, 0);
}

bool Estimator::plausibleSpecificForce() const {
  // Mean over the window's intervals of |dv_i| / dt_i, the specific force's magnitude: walking
  // leaves it near g; an IMU glitch or saturation does not, and would corrupt the start.
  double sum = 0.0;
  for (int i = 1; i <= newest_; ++i) {
    const auto& pre = *window_.preintegration[static_cast<std::size_t>(i)];
    sum += pre.deltaV().norm() / std::max(pre.deltaTimeS(), 1e-9);
  }
  const double mean = sum / std::max(1, newest_);
  if (std::abs(mean - options_.gravity_m_s2) <= options_.failure.max_init_accel_deviation) {
    return true;
  }
  log::warn("initialization at {} ns deferred: mean specific force {:.2f} m/s^2 is not gravity",
            window_.t_ns[0], mean);
  return false;
}

void Estimator::finishInitialization() {
  // Gyroscope bias from the visual rotations, then re-integrate about it.
  const Eigen::Vector3d dbg = solveGyroBiasCorrection(window_, newest_);
  for (int i = 0; i <= newest_; ++i) {
    NavState s = window_.nav(i);
    s.gyro_bias += dbg;
    window_.setNav(i, s);
  }
  for (int i = 1; i <= newest_; ++i) {
    const NavState prev = window_.nav(i - 1);
    window_.preintegration[static_cast<std::size_t>(i)]->repropagate(prev.accel_bias,
                                                                     prev.gyro_bias);
  }
  // Velocities from the PnP positions (central differences, one-sided at the ends).
  for (int i = 0; i <= newest_; ++i) {
    const int a = std::max(0, i - 1), b = std::min(newest_, i + 1);
    const double dt = nsToSeconds(window_.t_ns[static_cast<std::size_t>(b)] -
                                  window_.t_ns[static_cast<std::size_t>(a)]);
    NavState s = window_.nav(i);
    s.v_world_body = (window_.nav(b).p_world_body - window_.nav(a).p_world_body) / dt;
    window_.setNav(i, s);
  }
  bias_prior_accel_ = window_.nav(0).accel_bias;
  bias_prior_gyro_ = window_.nav(0).gyro_bias;
  log::info("initialized at {} ns: gyro bias ({:.4f}, {:.4f}, {:.4f}) rad/s", window_.t_ns[0],
            window_.nav(0).gyro_bias.x(), window_.nav(0).gyro_bias.y(),
            window_.nav(0).gyro_bias.z());
}

FrameResult Estimator::processFrame(const vision::FrameFeatures& frame, TimeNs t_img) {
  FrameResult result;
  result.t_ns = t_img;
  result.num_features = static_cast<int>(frame.features.size());
  if (newest_ < 0) {
    initializeFirstFrame(t_img);
  } else if (!integrateTo(t_img)) {
    result.message = "IMU does not cover the frame";
    return result;
  } else {
    ++newest_;
  }
  const std::size_t slot = static_cast<std::size_t>(newest_);
  window_.feet[slot] = footFrameAt(
      t_img, newest_ > 0 ? std::optional<TimeNs>(window_.t_ns[slot - 1]) : std::nullopt);
  window_.mean_pixel_motion[slot] = frame.mean_pixel_motion;
  pruneLegData();
  const bool keyframe =
      !options_.use_vision ||
      features_.addFrame(newest_, frame, window_.td[0], options_.focal_length_px,
                         options_.keyframe.min_parallax_px, options_.keyframe.min_tracked,
                         options_.keyframe.min_long_tracks);
  result.keyframe = keyframe;
  const int W = options_.window_size;

  if (!initialized_ && !options_.use_vision) {
    // IMU and legs only: the first frame is gravity-aligned (initializeFirstFrame), at rest or
    // not; the leg factors make the velocity observable from the next frame on.
    initialized_ = true;
    restart_from_.reset();
    bias_prior_accel_ = window_.nav(0).accel_bias;
    bias_prior_gyro_ = window_.nav(0).gyro_bias;
    result.status = EstimatorStatus::kTracking;
    result.state = stateOf(newest_);
    updatePropagation();
    return result;
  }

  if (!initialized_) {
    result.status = EstimatorStatus::kInitializing;
    if (newest_ > 0 && !initializeWithPnP()) {
      // Not enough triangulated structure yet: restart the window from this frame.
      log::debug("PnP failed at {} ns: restarting initialization", t_img);
      restartInitialization(frame, t_img);
    }
    if (newest_ == W && !plausibleSpecificForce()) restartInitialization(frame, t_img);
    features_.triangulate(cameraPoses(), options_.max_depth_m);
    if (newest_ == W) {
      finishInitialization();
      initialized_ = true;
      restart_from_.reset();
      if (!optimize(result)) {
        resetWindow("optimization failed at initialization");
        result.status = EstimatorStatus::kReset;
        return result;
      }
      result.status = EstimatorStatus::kTracking;
      result.state = stateOf(newest_);
      const Stopwatch marginalization_time;
      marginalizeAndSlide(true);
      result.marginalization_ms = marginalization_time.elapsedMs();
      updatePropagation();
    }
    return result;
  }

  result.status = EstimatorStatus::kTracking;
  const EstimatorState previous = stateOf(newest_ - 1);
  features_.triangulate(cameraPoses(), options_.max_depth_m);
  const bool solved = optimize(result);
  const auto failure =
      solved ? detectFailure(previous) : std::optional<std::string>("solver failed");
  if (failure) {
    result.status = EstimatorStatus::kReset;
    result.message = *failure;
    restart_from_ = restartState(previous);
    resetWindow(*failure);
    return result;
  }
  if (vision_lost_since_) result.status = EstimatorStatus::kLegInertial;
  rejectOutliers();
  result.state = stateOf(newest_);
  rememberState(*result.state);
  const Stopwatch marginalization_time;
  marginalizeAndSlide(keyframe);
  result.marginalization_ms = marginalization_time.elapsedMs();
  features_.removeFailures();
  updatePropagation();
  return result;
}

bool Estimator::optimize(FrameResult& result) {
  const Stopwatch build_time;
  const Eigen::Vector3d g_world(0.0, 0.0, -options_.gravity_m_s2);
  for (int i = 1; i <= newest_; ++i) {
    const NavState prev = window_.nav(i - 1);
    auto& pre = *window_.preintegration[static_cast<std::size_t>(i)];
    if (pre.needsRepropagation(prev.accel_bias, prev.gyro_bias, options_.repropagate_accel_bias,
                               options_.repropagate_gyro_bias)) {
      pre.repropagate(prev.accel_bias, prev.gyro_bias);
    }
  }

  WindowSolver solver;
  PoseManifold* manifold = &pose_manifold_;
  for (int i = 0; i <= newest_; ++i) {
    solver.addStateBlock(window_.pose[static_cast<std::size_t>(i)].data(), 7, manifold);
    solver.addStateBlock(window_.speed_bias[static_cast<std::size_t>(i)].data(), 9);
    if (!options_.use_imu) {
      solver.setBlockConstant(window_.speed_bias[static_cast<std::size_t>(i)].data());
    }
  }
  for (auto& ext : window_.T_body_cam) {
    solver.addStateBlock(ext.data(), 7, manifold);
    if (!options_.estimate_extrinsics) solver.setBlockConstant(ext.data());
  }
  solver.addStateBlock(window_.td.data(), 1);
  if (!options_.estimate_td) {
    solver.setBlockConstant(window_.td.data());
  } else {
    // Far from the truth td has spurious minima (feature velocity x td absorbs the motion).
    solver.setBounds(window_.td.data(), 0, options_.td_s - options_.max_td_change_s,
                     options_.td_s + options_.max_td_change_s);
  }

  if (prior_) {
    solver.addResidual(std::make_unique<MarginalizationFactor>(prior_), nullptr, prior_blocks_);
  } else if (options_.use_imu) {
    // First window: anchor the biases of its oldest frame (marginalized into the prior later).
    solver.addResidual(makeBiasPrior(), nullptr, {window_.speed_bias[0].data()});
  }
  for (int i = 1; i <= newest_ && options_.use_imu; ++i) {
    const auto& pre = *window_.preintegration[static_cast<std::size_t>(i)];
    if (pre.deltaTimeS() > kMaxPreintegrationS) continue;
    solver.addResidual(std::make_unique<ImuFactor>(pre, g_world), nullptr,
                       {window_.pose[static_cast<std::size_t>(i - 1)].data(),
                        window_.speed_bias[static_cast<std::size_t>(i - 1)].data(),
                        window_.pose[static_cast<std::size_t>(i)].data(),
                        window_.speed_bias[static_cast<std::size_t>(i)].data()});
  }

  const Eigen::Matrix2d sqrt_info = options_.focal_length_px /
                                    options_.solver.reprojection_sigma_px *
                                    Eigen::Matrix2d::Identity();
  inverse_depth_.clear();
  inverse_depth_ids_.clear();
  inverse_depth_.reserve(features_.features().size());  // addresses must stay put
  double* ext0 = window_.T_body_cam[0].data();
  double* ext1 = window_.T_body_cam[1].data();
  double* td = window_.td.data();
  std::vector<std::uint64_t> behind_camera;
  for (const auto& [id, track] : features_.features()) {
    if (static_cast<int>(track.observations.size()) < options_.min_observations ||
        track.depth_m <= 0.0) {
      continue;
    }
    // One factor that cannot be evaluated at the start would abort the whole solve.
    if (!projectsInAllViews(track)) {
      behind_camera.push_back(id);
      continue;
    }
    inverse_depth_.push_back({{1.0 / track.depth_m}});
    inverse_depth_ids_.push_back(id);
    double* lambda = inverse_depth_.back().data();
    solver.addLandmarkBlock(lambda);
    const std::size_t a = static_cast<std::size_t>(track.anchor_frame);
    const FeatureFrameObservation& anchor = track.observations.front();
    for (std::size_t k = 0; k < track.observations.size(); ++k) {
      const FeatureFrameObservation& obs = track.observations[k];
      const std::size_t j = a + k;
      auto term = reprojectionTerm(
          anchor, obs, k == 0, sqrt_info, options_.solver.reprojection_huber_px,
          {window_.pose[a].data(), window_.pose[j].data(), ext0, ext1, lambda, td});
      if (!term) continue;
      solver.addResidual(std::move(term->cost), term->robust ? reprojection_loss_.get() : nullptr,
                         {term->blocks.begin(), term->blocks.begin() + term->num_blocks});
    }
  }
  for (const std::uint64_t id : behind_camera) features_.features().at(id).failed = true;
  result.num_window_features = static_cast<int>(inverse_depth_.size());

  updateLegWeight();
  result.gamma = leg_weight_.gamma;
  result.gamma_eigenvalues = leg_weight_.lambda_scaled;
  std::vector<LegTerm> leg_terms;
  std::vector<std::optional<WindowSolver::ResidualId>> leg_blocks;
  for (int j = 1; j <= newest_; ++j) {
    for (LegTerm& term : legFactors(j)) {
      leg_blocks.emplace_back(
          solver.addResidual(std::make_unique<LegFactor>(term.pair), term.loss.get(),
                             {window_.pose[static_cast<std::size_t>(j - 1)].data(),
                              window_.pose[static_cast<std::size_t>(j)].data()}));
      leg_terms.push_back(std::move(term));
    }
  }
  result.build_ms = build_time.elapsedMs();

  WindowSolverOptions solver_options;
  solver_options.backend = options_.solver.backend;
  solver_options.max_num_iterations = options_.solver.max_num_iterations;
  solver_options.max_solver_time_s = options_.solver.max_solver_time_s;
  solver_options.function_tolerance = options_.solver.function_tolerance;
  const NavState oldest_before = window_.nav(0);
  const Stopwatch solve_time;
  WindowSolverSummary summary = solver.solve(solver_options);
  countSteps(summary, result);
  log::debug(
      "solve at {} ns: {} residual blocks, {} steps ({} accepted), cost {:.6g} -> {:.6g}, "
      "last step -{:.2e} of the cost; ms: evaluation {:.2f}, linear solver {:.2f}, total {:.2f}",
      window_.t_ns[static_cast<std::size_t>(newest_)], summary.num_residual_blocks,
      summary.tried_steps, summary.accepted_steps, summary.initial_cost, summary.final_cost,
      summary.last_relative_cost_change, summary.evaluation_ms, summary.linear_solver_ms,
      summary.total_ms);
  // Slip gate: a foot whose residual is implausible at the solution did not stay put; its
  // interval is marked as not in contact (for good) and the window is solved again without it.
  bool gated = false;
  for (std::size_t t = 0; t < leg_terms.size() && options_.legs.gate; ++t) {
    if (legChi2(leg_terms[t]) <= options_.legs.gate_chi2) continue;
    solver.removeResidual(*leg_blocks[t]);
    leg_blocks[t].reset();
    window_.feet[static_cast<std::size_t>(leg_terms[t].slot_j)]
        .contact_since_previous[static_cast<std::size_t>(leg_terms[t].leg)] = false;
    ++result.leg_factors_gated;
    gated = true;
  }
  if (gated) {
    summary = solver.solve(solver_options);
    countSteps(summary, result);
  }
  holdGauge(oldest_before);
  result.solver_ms = solve_time.elapsedMs();
  for (const auto& id : leg_blocks) {
    if (!id) continue;
    ++result.leg_factors;
    double cost = 0.0;
    if (solver.residualCost(*id, &cost)) result.leg_cost += cost;
  }

  auto& tracks = features_.features();
  for (std::size_t f = 0; f < inverse_depth_.size(); ++f) {
    FeatureTrack& track = tracks.at(inverse_depth_ids_[f]);
    const double lambda = inverse_depth_[f][0];
    if (std::isfinite(lambda) && lambda > 1.0 / options_.max_depth_m) {
      track.depth_m = 1.0 / lambda;
    } else {
      track.failed = true;
    }
  }
  return summary.usable;
}

std::unique_ptr<ceres::CostFunction> Estimator::makeBiasPrior() const {
  return std::make_unique<BiasPriorFactor>(bias_prior_accel_, bias_prior_gyro_,
                                           options_.initial_accel_bias_sigma,
                                           options_.initial_gyro_bias_sigma);
}

void Estimator::holdGauge(const NavState& oldest_before) {
  // Yaw about gravity and position are unobservable: keep the oldest frame's yaw and position
  // where they were before the solve (VINS-Fusion does the same), rotating the whole window.
  const NavState oldest_after = window_.nav(0);
  const Eigen::Matrix3d R_diff = so3::rotZ(so3::yaw(oldest_before.q_world_body.toRotationMatrix()) -
                                           so3::yaw(oldest_after.q_world_body.toRotationMatrix()));
  const Eigen::Quaterniond q_diff(R_diff);
  for (int i = 0; i <= newest_; ++i) {
    NavState s = window_.nav(i);
    s.p_world_body =
        R_diff * (s.p_world_body - oldest_after.p_world_body) + oldest_before.p_world_body;
    s.q_world_body = (q_diff * s.q_world_body).normalized();
    s.v_world_body = R_diff * s.v_world_body;
    window_.setNav(i, s);
  }
}

std::vector<std::optional<double>> Estimator::reprojectionErrorsPx(
    const FeatureTrack& track) const {
  // Every observation but the anchor's left one, at the current states; nullopt: behind the camera.
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Se3 T_b_c0 = window_.T_body_cam_of(0), T_b_c1 = window_.T_body_cam_of(1);
  const int a = track.anchor_frame;
  const FeatureFrameObservation& anchor = track.observations.front();
  std::vector<std::optional<double>> errors;
  Eigen::Vector2d r;
  for (std::size_t k = 0; k < track.observations.size(); ++k) {
    const FeatureFrameObservation& obs = track.observations[k];
    const int j = a + static_cast<int>(k);
    for (const bool right : {false, true}) {
      if ((right && !obs.stereo) || (!right && k == 0)) continue;
      if (reprojectionResidual(makePair(anchor, obs, right, I), window_.T_world_body(a),
                               window_.T_world_body(j), T_b_c0, right ? T_b_c1 : T_b_c0,
                               1.0 / track.depth_m, window_.td[0], &r)) {
        errors.emplace_back(r.norm() * options_.focal_length_px);
      } else {
        errors.emplace_back(std::nullopt);
      }
    }
  }
  return errors;
}

bool Estimator::projectsInAllViews(const FeatureTrack& track) const {
  for (const auto& e : reprojectionErrorsPx(track)) {
    if (!e) return false;
  }
  return true;
}

void Estimator::rejectOutliers() {
  for (auto& [id, track] : features_.features()) {
    if (track.failed || track.depth_m <= 0.0 ||
        static_cast<int>(track.observations.size()) < options_.min_observations) {
      continue;
    }
    const auto errors = reprojectionErrorsPx(track);
    double error_sum = 0.0;
    for (const auto& e : errors) error_sum += e ? *e : 1e3;  // 1e3 px: behind the camera
    if (!errors.empty() &&
        error_sum / static_cast<double>(errors.size()) > options_.outlier_reprojection_px) {
      track.failed = true;
    }
  }
}

std::optional<std::string> Estimator::detectFailure(const EstimatorState& previous) {
  const EstimatorState now = stateOf(newest_);
  const FailureOptions& f = options_.failure;
  if (!now.T_world_body.translation().allFinite() || !now.v_world_body.allFinite() ||
      !now.accel_bias.allFinite() || !now.gyro_bias.allFinite()) {
    return std::string("non-finite state");
  }
  int tracked = 0;
  for (const auto& [id, track] : features_.features()) {
    if (track.depth_m > 0.0 && track.endFrame() == newest_ && !track.failed) ++tracked;
  }
  lost_frames_ = options_.use_vision && tracked < f.min_tracked_features ? lost_frames_ + 1 : 0;
  if (lost_frames_ >= f.lost_frames && !vision_lost_since_) {
    const std::string what = "vision lost: fewer than " + std::to_string(f.min_tracked_features) +
                             " tracked features for " + std::to_string(lost_frames_) + " frames";
    if (!f.leg_fallback || !legFactorsAvailable()) {
      if (f.enabled) return what;
    } else {
      vision_lost_since_ = now.t_ns;
      log::warn("{} at {} ns; continuing on IMU and legs (leg_inertial) until features return",
                what, now.t_ns);
    }
  } else if (lost_frames_ == 0 && vision_lost_since_) {
    log::warn("vision back at {} ns after {:.2f} s on IMU and legs: {} tracked features; tracking",
              now.t_ns, nsToSeconds(now.t_ns - *vision_lost_since_), tracked);
    vision_lost_since_.reset();
  }
  if (!f.enabled) return std::nullopt;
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
      M_PI;
  if (angle_deg > f.max_rotation_jump_deg) {
    return "rotation jumped " + std::to_string(angle_deg) + " deg between frames";
  }
  return std::nullopt;
}

void Estimator::rememberState(const EstimatorState& state) {
  recent_states_.push_back(state);
  const TimeNs keep = secondsToNs(options_.failure.restart_lookback_s + 1.0);
  while (recent_states_.size() > 1 && state.t_ns - recent_states_.front().t_ns > keep) {
    recent_states_.pop_front();
  }
}

EstimatorState Estimator::restartState(const EstimatorState& previous) {
  // The newest state at least restart_lookback_s before the failure and (after a reset) at
  // least as long after the re-initialization: a failure soon after one distrusts the new start
  // too, and goes back to the anchor of the last reset.
  const TimeNs lookback = secondsToNs(options_.failure.restart_lookback_s);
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

void Estimator::resetWindow(const std::string& reason) {
  ++reset_count_;
  log::warn("estimator reset #{}: {}; re-initializing", reset_count_, reason);
  features_.clear();
  prior_.reset();
  prior_blocks_.clear();
  initialized_ = false;
  lost_frames_ = 0;
  vision_lost_since_.reset();
  recent_states_.clear();
  newest_ = -1;
  propagated_.reset();
  for (auto& pre : window_.preintegration) pre.reset();
}

void Estimator::marginalizeAndSlide(bool keyframe) {
  if (newest_ < options_.window_size) return;
  if (keyframe) {
    if (initialized_) marginalizeOldest();
    slideOldest();
  } else {
    if (initialized_) marginalizeSecondNewest();
    slideSecondNewest();
  }
}

Marginalizer Estimator::windowMarginalizer() const {
  Marginalizer marginalizer;
  for (const auto& pose : window_.pose) marginalizer.setBlockKind(pose.data(), BlockKind::kPose);
  for (const auto& ext : window_.T_body_cam) {
    marginalizer.setBlockKind(ext.data(), BlockKind::kPose);
    if (!options_.estimate_extrinsics) marginalizer.setBlockConstant(ext.data());
  }
  if (!options_.estimate_td) marginalizer.setBlockConstant(window_.td.data());
  return marginalizer;
}

void Estimator::marginalizeOldest() {
  const Eigen::Vector3d g_world(0.0, 0.0, -options_.gravity_m_s2);
  Marginalizer marginalizer = windowMarginalizer();
  double* pose0 = window_.pose[0].data();
  double* sb0 = window_.speed_bias[0].data();
  if (prior_) {
    std::vector<bool> drop;
    for (double* b : prior_blocks_) drop.push_back(b == pose0 || b == sb0);
    marginalizer.addTerm(
        {std::make_shared<MarginalizationFactor>(prior_), nullptr, prior_blocks_, drop});
  } else if (options_.use_imu) {
    marginalizer.addTerm(
        {std::shared_ptr<const ceres::CostFunction>(makeBiasPrior()), nullptr, {sb0}, {true}});
  }
  const auto& pre1 = window_.preintegration[1];
  if (options_.use_imu && pre1 && pre1->deltaTimeS() <= kMaxPreintegrationS) {
    marginalizer.addTerm({std::make_shared<ImuFactor>(*pre1, g_world),
                          nullptr,
                          {pose0, sb0, window_.pose[1].data(), window_.speed_bias[1].data()},
                          {true, true, false, false}});
  }
  for (const LegTerm& term : legFactors(1)) {
    marginalizer.addTerm({std::make_shared<LegFactor>(term.pair),
                          term.loss,
                          {pose0, window_.pose[1].data()},
                          {true, false}});
  }
  const Eigen::Matrix2d sqrt_info = options_.focal_length_px /
                                    options_.solver.reprojection_sigma_px *
                                    Eigen::Matrix2d::Identity();
  std::shared_ptr<const ceres::LossFunction> loss(reprojection_loss_.get(),
                                                  [](const ceres::LossFunction*) {});
  double* ext0 = window_.T_body_cam[0].data();
  double* ext1 = window_.T_body_cam[1].data();
  double* td = window_.td.data();
  for (std::size_t f = 0; f < inverse_depth_ids_.size(); ++f) {
    const FeatureTrack& track = features_.features().at(inverse_depth_ids_[f]);
    if (track.anchor_frame != 0) continue;
    double* lambda = inverse_depth_[f].data();
    const FeatureFrameObservation& anchor = track.observations.front();
    for (std::size_t k = 0; k < track.observations.size(); ++k) {
      const FeatureFrameObservation& obs = track.observations[k];
      auto term =
          reprojectionTerm(anchor, obs, k == 0, sqrt_info, options_.solver.reprojection_huber_px,
                           {pose0, window_.pose[k].data(), ext0, ext1, lambda, td});
      if (!term) continue;
      MarginalizationTerm m{std::move(term->cost), term->robust ? loss : nullptr, {}, {}};
      for (int b = 0; b < term->num_blocks; ++b) {
        double* block = term->blocks[static_cast<std::size_t>(b)];
        m.parameter_blocks.push_back(block);
        m.drop.push_back(block == pose0 || block == lambda);  // the oldest frame and its landmark
      }
      marginalizer.addTerm(std::move(m));
    }
  }
  auto prior = marginalizer.marginalize();
  if (!prior) {
    prior_.reset();
    prior_blocks_.clear();
    return;
  }
  // After the slide, slot i's values live in slot i - 1.
  prior_blocks_.clear();
  for (auto& block : prior->blocks) {
    double* address = block.address;
    for (int i = 1; i < window_.size(); ++i) {
      if (address == window_.pose[static_cast<std::size_t>(i)].data()) {
        address = window_.pose[static_cast<std::size_t>(i - 1)].data();
      } else if (address == window_.speed_bias[static_cast<std::size_t>(i)].data()) {
        address = window_.speed_bias[static_cast<std::size_t>(i - 1)].data();
      }
    }
    prior_blocks_.push_back(address);
  }
  prior_ = std::make_shared<const MarginalizationPrior>(std::move(*prior));
}

void Estimator::marginalizeSecondNewest() {
  if (!prior_) return;
  const int second = newest_ - 1;
  double* pose_s = window_.pose[static_cast<std::size_t>(second)].data();
  double* sb_s = window_.speed_bias[static_cast<std::size_t>(second)].data();
  std::vector<bool> drop;
  bool any = false;
  for (double* b : prior_blocks_) {
    drop.push_back(b == pose_s || b == sb_s);
    any = any || drop.back();
  }
  if (!any) return;
  Marginalizer marginalizer = windowMarginalizer();
  marginalizer.addTerm(
      {std::make_shared<MarginalizationFactor>(prior_), nullptr, prior_blocks_, drop});
  auto prior = marginalizer.marginalize();
  prior_blocks_.clear();
  if (!prior) {
    prior_.reset();
    return;
  }
  double* pose_n = window_.pose[static_cast<std::size_t>(newest_)].data();
  double* sb_n = window_.speed_bias[static_cast<std::size_t>(newest_)].data();
  for (auto& block : prior->blocks) {
    double* address = block.address;
    if (address == pose_n) address = pose_s;
    if (address == sb_n) address = sb_s;
    prior_blocks_.push_back(address);
  }
  prior_ = std::make_shared<const MarginalizationPrior>(std::move(*prior));
}

void Estimator::slideOldest() {
  const Se3 T_b_c0 = window_.T_body_cam_of(0);
  const Se3 T_w_c_old = window_.T_world_body(0) * T_b_c0;
  const Se3 T_w_c_new = window_.T_world_body(1) * T_b_c0;
  for (int i = 0; i < newest_; ++i) {
    const std::size_t a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(i + 1);
    window_.t_ns[a] = window_.t_ns[b];
    window_.pose[a] = window_.pose[b];
    window_.speed_bias[a] = window_.speed_bias[b];
    window_.preintegration[a] = std::move(window_.preintegration[b]);
    window_.feet[a] = window_.feet[b];
    window_.mean_pixel_motion[a] = window_.mean_pixel_motion[b];
  }
  window_.preintegration[0].reset();
  if (initialized_) {
    features_.removeOldest(T_w_c_old, T_w_c_new);
  } else {
    features_.removeOldestUninitialized();
  }
  --newest_;
}

void Estimator::slideSecondNewest() {
  const std::size_t s = static_cast<std::size_t>(newest_ - 1),
                    n = static_cast<std::size_t>(newest_);
  auto& merged = window_.preintegration[s];
  const auto& last = window_.preintegration[n];
  if (merged && last) {
    const auto& samples = last->samples();
    for (std::size_t k = 1; k < samples.size(); ++k) {
      merged->integrate(samples[k], last->pieceGaps()[k - 1]);
    }
  }
  window_.t_ns[s] = window_.t_ns[n];
  window_.pose[s] = window_.pose[n];
  window_.speed_bias[s] = window_.speed_bias[n];
  window_.preintegration[n].reset();
  // The merged interval is in contact only where both halves were.
  FootFrame merged_feet = window_.feet[n];
  for (std::size_t l = 0; l < merged_feet.contact_since_previous.size(); ++l) {
    merged_feet.contact_since_previous[l] =
        merged_feet.contact_since_previous[l] && window_.feet[s].contact_since_previous[l];
  }
  window_.feet[s] = merged_feet;
  window_.mean_pixel_motion[s] = window_.mean_pixel_motion[n];
  features_.removeSecondNewest(newest_ - 1);
  --newest_;
}

void Estimator::updatePropagation() {
  if (!initialized_ || newest_ < 0) return;
  const Eigen::Vector3d g_world(0.0, 0.0, -options_.gravity_m_s2);
  if (!propagated_ || propagated_->t_ns < window_.t_ns[static_cast<std::size_t>(newest_)]) {
    propagated_ = stateOf(newest_);
    last_propagated_sample_.reset();
  }
  for (const ImuSample& sample : imu_) {
    if (sample.t_ns <= propagated_->t_ns) {
      last_propagated_sample_ = sample;
      continue;
    }
    if (!last_propagated_sample_) {
      last_propagated_sample_ = sample;
      continue;
    }
    const ImuSample& a = *last_propagated_sample_;
    const double dt = nsToSeconds(sample.t_ns - propagated_->t_ns);
    const Eigen::Matrix3d R0 = propagated_->T_world_body.rotation();
    const Eigen::Vector3d w = 0.5 * (a.gyro_rad_s + sample.gyro_rad_s) - propagated_->gyro_bias;
    const Eigen::Matrix3d R1 = R0 * so3::exp(w * dt);
    const Eigen::Vector3d acc = 0.5 * (R0 * (a.accel_m_s2 - propagated_->accel_bias) +
                                       R1 * (sample.accel_m_s2 - propagated_->accel_bias)) +
                                g_world;
    const Eigen::Vector3d p = propagated_->T_world_body.translation() +
                              propagated_->v_world_body * dt + 0.5 * acc * dt * dt;
    propagated_->v_world_body += acc * dt;
    propagated_->T_world_body = Se3(R1, p);
    propagated_->t_ns = sample.t_ns;
    last_propagated_sample_ = sample;
    if (imu_rate_callback_) imu_rate_callback_(*propagated_);
  }
}

}  // namespace walkvio::estimator
