// Back-end speed (issue 9), one thread: the pieces of a window optimization, each timed per call
// by Google Benchmark (time column = one call), and the whole back end on a generated walk.
//  - Preintegration: integrating 10 IMU samples at 100 Hz (a 0.1 s interval) from a fresh
//    Preintegration; repropagating those 10 samples about a new bias.
//  - Factor Evaluate with all Jacobians: IMU (15 x {7, 9, 7, 9}), reprojection mono two-frame
//    (2 x {7, 7, 7, 1, 1}), stereo two-frame (2 x {7, 7, 7, 7, 1, 1}), stereo one-frame
//    (2 x {7, 7, 1, 1}), leg (3 x {7, 7}) and a marginalization prior of window size (10 poses,
//    10 speed-bias blocks, both extrinsics and td: 163 rows).
//  - Leg kinematics of ANYmal C (config/robots/anymal_c.yaml): foot position + Jacobian of one
//    leg, and of all four.
//  - Window: the Estimator over 8 s of a generated circle walk (seed 21, small motion), images
//    tracked once beforehand so only the back end is timed; vio (arg 0) and walk-vio (arg 1, leg
//    factors with the adaptive weight). Solver iteration-bound (max_solver_time_s = 10, at most
//    the default max_num_iterations), so every run does the same work. One benchmark iteration = the
//    whole sequence; counters over the frames that were optimized (status tracking):
//    solver_median_ms / solver_p99_ms (the Ceres solve), build_median_ms (factor construction),
//    marg_median_ms / marg_p99_ms (marginalization and slide), backend_ms_per_frame (all estimator
//    time over all frames), iterations (mean Ceres iterations).
// Run: walkvio_bench_backend --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "walkvio/core/so3.hpp"
#include "walkvio/core/stopwatch.hpp"
#include "walkvio/estimator/estimator.hpp"
#include "walkvio/estimator/factors/imu_factor.hpp"
#include "walkvio/estimator/factors/leg_factor.hpp"
#include "walkvio/estimator/factors/marginalization.hpp"
#include "walkvio/estimator/factors/reprojection_factor.hpp"
#include "walkvio/legs/leg_kinematics.hpp"
#include "walkvio/odometry/robot_config_yaml.hpp"
#include "walkvio/sim/generator.hpp"
#include "walkvio/sim/motion_profile_yaml.hpp"
#include "walkvio/vision/feature_tracker.hpp"

namespace {

namespace est = walkvio::estimator;
using walkvio::ImuSample;
using walkvio::Se3;
using walkvio::TimeNs;

constexpr TimeNs kImuPeriodNs = 10'000'000;  // 100 Hz
constexpr int kImuSamples = 10;

/// 10 samples of a walking-like motion (fixed, smooth) at 100 Hz.
std::vector<ImuSample> imuSamples() {
  std::vector<ImuSample> samples;
  for (int k = 0; k <= kImuSamples; ++k) {
    const double t = 0.01 * k;
    ImuSample s;
    s.t_ns = kImuPeriodNs * k;
    s.gyro_rad_s = Eigen::Vector3d(0.1 * std::sin(9.0 * t), 0.05 * std::cos(9.0 * t), 0.2);
    s.accel_m_s2 = Eigen::Vector3d(0.3 * std::cos(9.0 * t), 0.1, 9.81 + 0.8 * std::sin(18.0 * t));
    samples.push_back(s);
  }
  return samples;
}

walkvio::imu::Preintegration preintegrated() {
  const std::vector<ImuSample> samples = imuSamples();
  walkvio::imu::Preintegration p(samples[0], Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                 walkvio::imu::ImuNoise{});
  for (std::size_t k = 1; k < samples.size(); ++k) p.integrate(samples[k]);
  return p;
}

void BM_PreintegrationIntegrate10(benchmark::State& state) {
  const std::vector<ImuSample> samples = imuSamples();
  const walkvio::imu::ImuNoise noise;
  for (auto _ : state) {
    walkvio::imu::Preintegration p(samples[0], Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                   noise);
    for (std::size_t k = 1; k < samples.size(); ++k) p.integrate(samples[k]);
    benchmark::DoNotOptimize(p.deltaP());
  }
}
BENCHMARK(BM_PreintegrationIntegrate10);

void BM_PreintegrationRepropagate10(benchmark::State& state) {
  walkvio::imu::Preintegration p = preintegrated();
  const std::array<Eigen::Vector3d, 2> accel_bias{Eigen::Vector3d(0.02, -0.01, 0.03),
                                                  Eigen::Vector3d(-0.01, 0.02, 0.0)};
  const std::array<Eigen::Vector3d, 2> gyro_bias{Eigen::Vector3d(0.001, 0.002, -0.001),
                                                 Eigen::Vector3d(-0.002, 0.0, 0.001)};
  std::size_t k = 0;
  for (auto _ : state) {
    p.repropagate(accel_bias[k & 1U], gyro_bias[k & 1U]);
    ++k;
    benchmark::DoNotOptimize(p.deltaP());
  }
}
BENCHMARK(BM_PreintegrationRepropagate10);

/// Parameter blocks of two window frames 0.1 s apart, the stereo rig and a feature.
struct Blocks {
  std::array<double, 7> pose_i{0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 1.0};
  std::array<double, 7> pose_j{};
  std::array<double, 9> speed_bias_i{0.2, 0.0, 0.0, 0.01, -0.02, 0.03, 0.001, 0.002, -0.001};
  std::array<double, 9> speed_bias_j{0.21, 0.01, 0.0, 0.01, -0.02, 0.03, 0.001, 0.002, -0.001};
  std::array<double, 7> cam0{};
  std::array<double, 7> cam1{};
  std::array<double, 1> inverse_depth{1.0 / 3.0};
  std::array<double, 1> td{0.0};

  Blocks() {
    const Eigen::Quaterniond q_j(walkvio::so3::expQuat(Eigen::Vector3d(0.01, -0.005, 0.02)));
    pose_j = {0.02, 0.001, 0.5, q_j.x(), q_j.y(), q_j.z(), q_j.w()};
    // Cameras looking forward (body x) from the front of the body, 11 cm baseline.
    Eigen::Matrix3d R_body_cam;
    R_body_cam << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    const Eigen::Quaterniond q_c(R_body_cam);
    cam0 = {0.3, 0.055, 0.0, q_c.x(), q_c.y(), q_c.z(), q_c.w()};
    cam1 = {0.3, -0.055, 0.0, q_c.x(), q_c.y(), q_c.z(), q_c.w()};
  }
};

Se3 se3Of(const std::array<double, 7>& b) {
  return Se3(Eigen::Quaterniond(b[6], b[3], b[4], b[5]), Eigen::Vector3d(b[0], b[1], b[2]));
}

/// An observation consistent with the blocks (small image velocities, td recorded 0).
est::FeatureObservationPair observation(const Blocks& b, bool same_frame, bool other_camera) {
  est::FeatureObservationPair obs;
  obs.x_i = Eigen::Vector3d(0.1, -0.05, 1.0);
  const Se3 T_w_ca = se3Of(b.pose_i) * se3Of(b.cam0);
  const Se3 T_w_co =
      se3Of(same_frame ? b.pose_i : b.pose_j) * se3Of(other_camera ? b.cam1 : b.cam0);
  const Eigen::Vector3d P_o = T_w_co.inverse() * (T_w_ca * (obs.x_i / b.inverse_depth[0]));
  obs.x_j = Eigen::Vector3d(P_o.x() / P_o.z() + 1e-3, P_o.y() / P_o.z() - 5e-4, 1.0);
  obs.velocity_i = Eigen::Vector2d(0.02, -0.01);
  obs.velocity_j = Eigen::Vector2d(0.03, 0.01);
  obs.sqrt_information = Eigen::Matrix2d::Identity() * (400.0 / 1.5);
  return obs;
}

/// Evaluate with the residuals and the Jacobians of the blocks not in `constant` (every one by
/// default), buffers sized from the cost function.
template <std::size_t N>
void evaluateLoop(benchmark::State& state, const ceres::CostFunction& cost,
                  const std::array<const double*, N>& parameters,
                  const std::array<bool, N>& constant = {}) {
  std::vector<double> residuals(static_cast<std::size_t>(cost.num_residuals()));
  std::vector<std::vector<double>> storage;
  std::array<double*, N> jacobians{};
  for (std::size_t b = 0; b < N; ++b) {
    storage.emplace_back(residuals.size() *
                         static_cast<std::size_t>(cost.parameter_block_sizes()[b]));
    jacobians[b] = constant[b] ? nullptr : storage.back().data();
  }
  for (auto _ : state) {
    const bool ok = cost.Evaluate(parameters.data(), residuals.data(), jacobians.data());
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
  if (!cost.Evaluate(parameters.data(), residuals.data(), jacobians.data())) {
    state.SkipWithError("Evaluate failed");
  }
}

void BM_ImuFactorEvaluate(benchmark::State& state) {
  const walkvio::imu::Preintegration p = preintegrated();
  const est::ImuFactor factor(p, Eigen::Vector3d(0.0, 0.0, -9.81));
  const Blocks b;
  evaluateLoop<4>(state, factor,
                  {b.pose_i.data(), b.speed_bias_i.data(), b.pose_j.data(), b.speed_bias_j.data()});
}
BENCHMARK(BM_ImuFactorEvaluate);

void BM_ReprojectionMonoTwoFrameEvaluate(benchmark::State& state) {
  const Blocks b;
  const est::ReprojectionTwoFrameOneCamFactor factor(observation(b, false, false));
  evaluateLoop<5>(
      state, factor,
      {b.pose_i.data(), b.pose_j.data(), b.cam0.data(), b.inverse_depth.data(), b.td.data()});
}
BENCHMARK(BM_ReprojectionMonoTwoFrameEvaluate);

void BM_ReprojectionStereoTwoFrameEvaluate(benchmark::State& state) {
  const Blocks b;
  const est::ReprojectionTwoFrameTwoCamFactor factor(observation(b, false, true));
  evaluateLoop<6>(state, factor,
                  {b.pose_i.data(), b.pose_j.data(), b.cam0.data(), b.cam1.data(),
                   b.inverse_depth.data(), b.td.data()});
}
BENCHMARK(BM_ReprojectionStereoTwoFrameEvaluate);

void BM_ReprojectionStereoOneFrameEvaluate(benchmark::State& state) {
  const Blocks b;
  const est::ReprojectionOneFrameTwoCamFactor factor(observation(b, true, true));
  evaluateLoop<4>(state, factor,
                  {b.cam0.data(), b.cam1.data(), b.inverse_depth.data(), b.td.data()});
}
BENCHMARK(BM_ReprojectionStereoOneFrameEvaluate);

/// Left and right observation of frame j in one block (what the window uses for stereo).
void BM_ReprojectionStereoBlockEvaluate(benchmark::State& state) {
  const Blocks b;
  const est::ReprojectionTwoFrameStereoFactor factor(observation(b, false, false),
                                                     observation(b, false, true), 1.0);
  evaluateLoop<6>(state, factor,
                  {b.pose_i.data(), b.pose_j.data(), b.cam0.data(), b.cam1.data(),
                   b.inverse_depth.data(), b.td.data()});
}
BENCHMARK(BM_ReprojectionStereoBlockEvaluate);

/// The stereo observation as the window evaluates it: extrinsics and td constant. The pair of
/// blocks it replaced, for comparison.
void BM_ReprojectionStereoBlockWindowEvaluate(benchmark::State& state) {
  const Blocks b;
  const est::ReprojectionTwoFrameStereoFactor factor(observation(b, false, false),
                                                     observation(b, false, true), 1.0);
  evaluateLoop<6>(state, factor,
                  {b.pose_i.data(), b.pose_j.data(), b.cam0.data(), b.cam1.data(),
                   b.inverse_depth.data(), b.td.data()},
                  {false, false, true, true, false, true});
}
BENCHMARK(BM_ReprojectionStereoBlockWindowEvaluate);

void BM_ReprojectionStereoPairWindowEvaluate(benchmark::State& state) {
  const Blocks b;
  const est::ReprojectionTwoFrameOneCamFactor left(observation(b, false, false));
  const est::ReprojectionTwoFrameTwoCamFactor right(observation(b, false, true));
  const std::array<const double*, 5> left_blocks{b.pose_i.data(), b.pose_j.data(), b.cam0.data(),
                                                 b.inverse_depth.data(), b.td.data()};
  const std::array<const double*, 6> right_blocks{b.pose_i.data(),        b.pose_j.data(),
                                                  b.cam0.data(),          b.cam1.data(),
                                                  b.inverse_depth.data(), b.td.data()};
  double r[2], J_pi[14], J_pj[14], J_l[2];
  double* left_jacobians[] = {J_pi, J_pj, nullptr, J_l, nullptr};
  double* right_jacobians[] = {J_pi, J_pj, nullptr, nullptr, J_l, nullptr};
  for (auto _ : state) {
    bool ok = left.Evaluate(left_blocks.data(), r, left_jacobians);
    ok = right.Evaluate(right_blocks.data(), r, right_jacobians) && ok;
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ReprojectionStereoPairWindowEvaluate);

void BM_LegFactorEvaluate(benchmark::State& state) {
  const Blocks b;
  est::LegFootPair pair;
  pair.s_i_body = Eigen::Vector3d(0.35, 0.2, -0.5);
  pair.s_j_body = se3Of(b.pose_j).inverse() * (se3Of(b.pose_i) * pair.s_i_body);
  pair.weight = Eigen::Matrix3d::Identity() * 50.0;
  const est::LegFactor factor(pair);
  evaluateLoop<2>(state, factor, {b.pose_i.data(), b.pose_j.data()});
}
BENCHMARK(BM_LegFactorEvaluate);

/// A full-rank prior over one window's kept blocks (random, fixed seed) and the blocks' values.
struct PriorSetup {
  static constexpr int kFrames = 10;
  std::vector<std::vector<double>> values;  ///< current values, slightly off x0
  std::shared_ptr<est::MarginalizationPrior> prior = std::make_shared<est::MarginalizationPrior>();

  PriorSetup() {
    std::mt19937 rng(7);
    std::normal_distribution<double> normal(0.0, 1.0);
    const auto add = [&](est::BlockKind kind, std::vector<double> x0) {
      est::MarginalizationPrior::Block block;
      block.kind = kind;
      block.ambient_size = static_cast<int>(x0.size());
      block.linearization_point = x0;
      std::vector<double> x = x0;
      for (int i = 0; i < (kind == est::BlockKind::kPose ? 3 : block.ambient_size); ++i) {
        x[static_cast<std::size_t>(i)] += 1e-3 * normal(rng);
      }
      if (kind == est::BlockKind::kPose) {
        const Eigen::Quaterniond q = Eigen::Quaterniond(x0[6], x0[3], x0[4], x0[5]) *
                                     walkvio::so3::expQuat(Eigen::Vector3d(1e-3, -2e-3, 5e-4));
        x[3] = q.x();
        x[4] = q.y();
        x[5] = q.z();
        x[6] = q.w();
      }
      values.push_back(x);
      prior->blocks.push_back(block);
    };
    const Blocks b;
    for (int k = 0; k < kFrames; ++k) {
      std::vector<double> pose(b.pose_j.begin(), b.pose_j.end());
      pose[0] += 0.02 * k;
      add(est::BlockKind::kPose, pose);
      add(est::BlockKind::kEuclidean,
          std::vector<double>(b.speed_bias_i.begin(), b.speed_bias_i.end()));
    }
    add(est::BlockKind::kPose, std::vector<double>(b.cam0.begin(), b.cam0.end()));
    add(est::BlockKind::kPose, std::vector<double>(b.cam1.begin(), b.cam1.end()));
    add(est::BlockKind::kEuclidean, {0.0});
    int cols = 0;
    for (const auto& block : prior->blocks) {
      cols += est::tangentSize(block.kind, block.ambient_size);
    }
    prior->jacobian = Eigen::MatrixXd(cols, cols);
    for (int c = 0; c < cols; ++c) {
      for (int r = 0; r < cols; ++r) prior->jacobian(r, c) = normal(rng);
    }
    prior->residual = Eigen::VectorXd(cols);
    for (int r = 0; r < cols; ++r) prior->residual(r) = normal(rng);
  }
};

void BM_MarginalizationPriorEvaluate(benchmark::State& state) {
  const PriorSetup setup;
  const est::MarginalizationFactor factor(setup.prior);
  std::vector<const double*> parameters;
  for (const auto& v : setup.values) parameters.push_back(v.data());
  std::vector<double> residuals(static_cast<std::size_t>(factor.num_residuals()));
  std::vector<std::vector<double>> storage;
  std::vector<double*> jacobians;
  for (const int size : factor.parameter_block_sizes()) {
    storage.emplace_back(residuals.size() * static_cast<std::size_t>(size));
    jacobians.push_back(storage.back().data());
  }
  for (auto _ : state) {
    const bool ok = factor.Evaluate(parameters.data(), residuals.data(), jacobians.data());
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
  state.counters["rows"] = static_cast<double>(factor.num_residuals());
}
BENCHMARK(BM_MarginalizationPriorEvaluate);

const walkvio::legs::LegKinematics& anymal() {
  static const walkvio::legs::LegKinematics kKinematics(walkvio::odometry::loadRobotConfig(
      std::string(WALKVIO_SOURCE_DIR) + "/config/robots/anymal_c.yaml"));
  return kKinematics;
}

/// A standing pose: HAA 0, HFE +-0.6, KFE -+1.2 (front legs knee back, hind legs knee forward).
Eigen::VectorXd standingJoints() {
  Eigen::VectorXd q(12);
  q << 0.0, 0.6, -1.2, 0.0, 0.6, -1.2, 0.0, -0.6, 1.2, 0.0, -0.6, 1.2;
  return q;
}

void BM_LegKinematicsOneLeg(benchmark::State& state) {
  const walkvio::legs::LegKinematics& kinematics = anymal();
  const Eigen::VectorXd q = standingJoints();
  for (auto _ : state) {
    const Eigen::Vector3d s = kinematics.footPositionBody(0, q);
    const Eigen::Matrix3d J = kinematics.footJacobianBody(0, q);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_LegKinematicsOneLeg);

void BM_LegKinematicsFourLegs(benchmark::State& state) {
  const walkvio::legs::LegKinematics& kinematics = anymal();
  const Eigen::VectorXd q = standingJoints();
  for (auto _ : state) {
    for (int leg = 0; leg < walkvio::kNumLegs; ++leg) {
      const Eigen::Vector3d s = kinematics.footPositionBody(leg, q);
      const Eigen::Matrix3d J = kinematics.footJacobianBody(leg, q);
      benchmark::DoNotOptimize(s);
      benchmark::DoNotOptimize(J);
    }
  }
}
BENCHMARK(BM_LegKinematicsFourLegs);

/// 8 s of a generated walk in stream order, the images already tracked.
struct Sequence {
  using Event = std::variant<ImuSample, walkvio::JointState, walkvio::ContactState,
                             walkvio::vision::FrameFeatures>;
  std::vector<Event> events;
  est::EstimatorOptions options;
  std::shared_ptr<const walkvio::legs::LegKinematics> kinematics;
  int frames = 0;

  Sequence() {
    const std::string src = WALKVIO_SOURCE_DIR;
    walkvio::sim::GeneratorConfig config;
    config.seed = 21;
    config.duration_s = 8.0;
    config.path.shape = walkvio::sim::PathShape::kCircle;
    config.motion = walkvio::sim::loadMotionProfile(src + "/config/sim/motion_small.yaml");
    config.robot = walkvio::odometry::loadRobotConfig(src + "/config/robots/anymal_c.yaml");
    const walkvio::sim::Generator gen(config);
    options.T_body_cam0 = gen.cameraRig().T_body_cam(0);
    options.T_body_cam1 = gen.cameraRig().T_body_cam(1);
    options.solver.max_solver_time_s = 10.0;  // iteration-bound: the same work every run
    const walkvio::sim::PinholeCamera pinhole;
    options.focal_length_px = pinhole.fx;
    options.legs.encoder_noise_rad = config.robot.encoder_noise_rad;
    kinematics = std::make_shared<const walkvio::legs::LegKinematics>(config.robot);
    const walkvio::vision::CameraModel camera(walkvio::vision::pinholeIntrinsics(
        pinhole.width, pinhole.height, pinhole.fx, pinhole.fy, pinhole.cx, pinhole.cy));
    walkvio::vision::FeatureTracker tracker(walkvio::vision::TrackerOptions{}, camera, camera,
                                            options.T_body_cam0.inverse() * options.T_body_cam1);
    walkvio::sim::SimStream stream = gen.stream();
    while (auto m = stream.next()) {
      if (const auto* imu = std::get_if<ImuSample>(&*m)) events.emplace_back(*imu);
      if (const auto* j = std::get_if<walkvio::JointState>(&*m)) events.emplace_back(*j);
      if (const auto* c = std::get_if<walkvio::ContactState>(&*m)) events.emplace_back(*c);
      if (const auto* f = std::get_if<walkvio::sim::StereoFrame>(&*m)) {
        events.emplace_back(tracker.track(f->t_ns, f->left, f->right));
        ++frames;
      }
    }
  }
};

const Sequence& sequence() {
  static const Sequence kSequence;  // generated and tracked once per process
  return kSequence;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  return v[i];
}

/// The estimator over the sequence; first arg 0: vio, 1: walk-vio (leg factors, adaptive
/// weight); second arg 0: the own window solver (default), 1: Ceres.
void BM_BackendWindow(benchmark::State& state) {
  const Sequence& seq = sequence();
  est::EstimatorOptions options = seq.options;
  options.legs.enabled = state.range(0) == 1;
  options.legs.adaptive = state.range(0) == 1;
  options.solver.backend =
      state.range(1) == 1 ? est::WindowSolverBackend::kCeres : est::WindowSolverBackend::kOwn;
  std::vector<double> solver, build, marg;
  double iterations = 0.0, backend_ms = 0.0;
  int tracking_frames = 0, runs = 0;
  for (auto _ : state) {
    est::Estimator estimator(options);
    if (options.legs.enabled) estimator.setLegKinematics(seq.kinematics);
    estimator.setFrameCallback([&](const est::FrameResult& r) {
      if (r.status != est::EstimatorStatus::kTracking) return;
      solver.push_back(r.solver_ms);
      build.push_back(r.build_ms);
      marg.push_back(r.marginalization_ms);
      iterations += r.solver_iterations;
      ++tracking_frames;
    });
    const walkvio::Stopwatch run_time;
    for (const Sequence::Event& e : seq.events) {
      if (const auto* imu = std::get_if<ImuSample>(&e)) estimator.addImu(*imu);
      if (const auto* j = std::get_if<walkvio::JointState>(&e)) estimator.addJoints(*j);
      if (const auto* c = std::get_if<walkvio::ContactState>(&e)) estimator.addContact(*c);
      if (const auto* f = std::get_if<walkvio::vision::FrameFeatures>(&e)) estimator.addFrame(*f);
    }
    estimator.flush();
    backend_ms += run_time.elapsedMs();
    ++runs;
  }
  if (tracking_frames == 0) {
    state.SkipWithError("the estimator never tracked");
    return;
  }
  state.counters["solver_median_ms"] = percentile(solver, 0.5);
  state.counters["solver_p99_ms"] = percentile(solver, 0.99);
  state.counters["build_median_ms"] = percentile(build, 0.5);
  state.counters["marg_median_ms"] = percentile(marg, 0.5);
  state.counters["marg_p99_ms"] = percentile(marg, 0.99);
  state.counters["backend_ms_per_frame"] = backend_ms / (runs * seq.frames);
  state.counters["iterations"] = iterations / tracking_frames;
  state.counters["tracking_frames"] = static_cast<double>(tracking_frames) / runs;
}
BENCHMARK(BM_BackendWindow)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond);

}  // namespace
