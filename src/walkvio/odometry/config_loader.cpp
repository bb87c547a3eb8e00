#include "walkvio/odometry/config_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <set>
#include <utility>

#include "walkvio/core/errors.hpp"
#include "walkvio/io/opencv_yaml.hpp"
#include "walkvio/io/yaml_key.hpp"

namespace walkvio::odometry {

namespace {

/// A YAML mapping whose keys must all be known: read() what exists, finish() rejects the rest.
class Section {
 public:
  /// `node` absent (undefined or null): every read keeps the defaults.
  Section(const YAML::Node& node, std::string file, std::string prefix)
      : present_(node.IsDefined() && !node.IsNull()),
        node_(node),
        file_(std::move(file)),
        prefix_(std::move(prefix)) {
    if (present_ && !node_.IsMap()) {
      throw ConfigError(file_, prefix_.empty() ? "<top>" : prefix_.substr(0, prefix_.size() - 1),
                        "expected a mapping");
    }
  }
  template <typename T>
  void read(const std::string& key, T& value) {
    used_.insert(key);
    if (!present_) return;
    const YAML::Node child = node_[key];
    if (!child.IsDefined()) return;
    try {
      value = child.as<T>();
    } catch (const YAML::Exception&) {
      throw ConfigError(file_, prefix_ + key, "has the wrong type");
    }
  }
  Section section(const std::string& key) {
    used_.insert(key);
    return Section(present_ ? node_[key] : YAML::Node(YAML::NodeType::Undefined), file_,
                   prefix_ + key + ".");
  }
  void finish() const {
    if (!present_) return;
    for (const auto& entry : node_) {
      const std::string key =
          io::yamlKeyName(entry.first, file_, prefix_.empty() ? "" : prefix_.substr(0, prefix_.size() - 1));
      if (!used_.count(key)) throw ConfigError(file_, prefix_ + key, "unknown key");
    }
  }

 private:
  bool present_;
  const YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> used_;
};

/// Each (key, value) must be a finite number > 0.
void requireFinitePositive(const std::string& path,
                           std::initializer_list<std::pair<const char*, double>> keyed) {
  for (const auto& [key, value] : keyed) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw ConfigError(path, key, "must be a finite number > 0");
    }
  }
}

void loadLegs(Section legs, const std::string& path, estimator::LegOptions& l,
              legs::ContactOptions& co) {
  legs.read("weight", l.weight);
  legs.read("leg_inertial_weight", l.leg_inertial_weight);
  legs.read("foot_sigma_m", l.foot_sigma_m);
  legs.read("slip_sigma_m_s", l.slip_sigma_m_s);
  requireFinitePositive(path, {{"legs.weight", l.weight},
                               {"legs.leg_inertial_weight", l.leg_inertial_weight}});
  std::string loss = l.loss == estimator::RobustLoss::kNone
                         ? "none"
                         : (l.loss == estimator::RobustLoss::kHuber ? "huber" : "cauchy");
  legs.read("loss", loss);
  if (loss == "none") {
    l.loss = estimator::RobustLoss::kNone;
  } else if (loss == "huber") {
    l.loss = estimator::RobustLoss::kHuber;
  } else if (loss == "cauchy") {
    l.loss = estimator::RobustLoss::kCauchy;
  } else {
    throw ConfigError(path, "legs.loss", "'" + loss + "' is not none, huber or cauchy");
  }
  legs.read("loss_scale", l.loss_scale);
  legs.read("gate", l.gate);
  legs.read("gate_chi2", l.gate_chi2);
  legs.read("max_sample_gap_s", l.max_sample_gap_s);
  legs.read("wait_for_data_s", l.wait_for_data_s);
  legs.read("joint_smoothing_s", l.joint_smoothing_s);
  if (!(l.joint_smoothing_s >= 0.0 && l.joint_smoothing_s <= 0.1)) {
    throw ConfigError(path, "legs.joint_smoothing_s", "must be in [0, 0.1] s");
  }
  legs.read("frame_rate_hz", l.frame_rate_hz);
  if (!(l.frame_rate_hz > 0.0)) throw ConfigError(path, "legs.frame_rate_hz", "must be > 0");
  Section adaptive = legs.section("adaptive");
  std::string form = estimator::toString(l.adaptive_weight.form);
  adaptive.read("gamma_form", form);
  const auto parsed = estimator::gammaFormFromString(form);
  if (!parsed) {
    throw ConfigError(path, "legs.adaptive.gamma_form",
                      "'" + form + "' is not paper, principal or isotropic");
  }
  l.adaptive_weight.form = *parsed;
  adaptive.read("lambda_ref_px2", l.adaptive_weight.lambda_ref_px2);
  adaptive.read("gamma_min", l.adaptive_weight.gamma_min);
  adaptive.read("gamma_max", l.adaptive_weight.gamma_max);
  adaptive.read("min_frames", l.adaptive_weight.min_frames);
  adaptive.finish();
  if (!(l.adaptive_weight.lambda_ref_px2 > 0.0)) {
    throw ConfigError(path, "legs.adaptive.lambda_ref_px2", "must be > 0");
  }
  if (!(l.adaptive_weight.gamma_min > 0.0) ||
      !(l.adaptive_weight.gamma_max >= l.adaptive_weight.gamma_min)) {
    throw ConfigError(path, "legs.adaptive.gamma_min", "need 0 < gamma_min <= gamma_max");
  }
  Section c = legs.section("contact");
  std::string source = legs::toString(co.source);
  c.read("source", source);
  try {
    co.source = legs::contactSourceFromString(source);
  } catch (const InvalidArgument& e) {
    throw ConfigError(path, "legs.contact.source", e.what());
  }
  c.read("force_on_N", co.force_on_N);
  c.read("force_off_N", co.force_off_N);
  c.read("min_hold_s", co.min_hold_s);
  c.read("force_mid_N", co.force_mid_N);
  c.read("force_scale_N", co.force_scale_N);
  c.read("probability_threshold", co.probability_threshold);
  c.read("probability_band", co.probability_band);
  c.read("kinematic_weight", co.kinematic_weight);
  c.read("kinematic_sigma_m_s", co.kinematic_sigma_m_s);
  c.finish();
  if (co.force_off_N > co.force_on_N) {
    throw ConfigError(path, "legs.contact.force_off_N", "must not exceed force_on_N");
  }
  legs.finish();
}

void loadOurs(const std::string& path, Config& config) {
  estimator::EstimatorOptions& o = config.estimator;
  vision::TrackerOptions& t = config.tracker;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ParseError(path, "cannot open file");
  } catch (const YAML::Exception& e) {
    throw ParseError(path, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
  Section top(root, path, "");
  Section est = top.section("estimator");
  est.read("window_size", o.window_size);
  est.read("gravity_m_s2", o.gravity_m_s2);
  est.read("use_imu", o.use_imu);
  est.read("estimate_extrinsics", o.estimate_extrinsics);
  est.read("estimate_td", o.estimate_td);
  est.read("td_s", o.td_s);
  est.read("max_td_change_s", o.max_td_change_s);
  est.read("min_observations", o.min_observations);
  est.read("outlier_reprojection_px", o.outlier_reprojection_px);
  est.read("max_depth_m", o.max_depth_m);
  est.read("initial_accel_bias_sigma", o.initial_accel_bias_sigma);
  est.read("initial_gyro_bias_sigma", o.initial_gyro_bias_sigma);
  est.read("repropagate_accel_bias", o.repropagate_accel_bias);
  est.read("repropagate_gyro_bias", o.repropagate_gyro_bias);
  Section solver = est.section("solver");
  solver.read("max_num_iterations", o.solver.max_num_iterations);
  solver.read("max_solver_time_s", o.solver.max_solver_time_s);
  solver.read("reprojection_huber_px", o.solver.reprojection_huber_px);
  solver.read("reprojection_sigma_px", o.solver.reprojection_sigma_px);
  solver.read("function_tolerance", o.solver.function_tolerance);
  std::string backend = o.solver.backend == estimator::WindowSolverBackend::kCeres ? "ceres" : "walkvio";
  solver.read("backend", backend);
  if (backend == "walkvio") {
    o.solver.backend = estimator::WindowSolverBackend::kOwn;
  } else if (backend == "ceres") {
    o.solver.backend = estimator::WindowSolverBackend::kCeres;
  } else {
    throw ConfigError(path, "estimator.solver.backend", "'" + backend + "' is not walkvio or ceres");
  }
  solver.finish();
  Section key = est.section("keyframe");
  key.read("min_parallax_px", o.keyframe.min_parallax_px);
  key.read("min_tracked", o.keyframe.min_tracked);
  key.read("min_long_tracks", o.keyframe.min_long_tracks);
  key.finish();
  Section fail = est.section("failure");
  fail.read("enabled", o.failure.enabled);
  fail.read("max_accel_bias", o.failure.max_accel_bias);
  fail.read("max_gyro_bias", o.failure.max_gyro_bias);
  fail.read("max_position_jump_m", o.failure.max_position_jump_m);
  fail.read("max_speed_m_s", o.failure.max_speed_m_s);
  fail.read("max_rotation_jump_deg", o.failure.max_rotation_jump_deg);
  fail.read("min_tracked_features", o.failure.min_tracked_features);
  fail.read("lost_frames", o.failure.lost_frames);
  fail.read("leg_fallback", o.failure.leg_fallback);
  fail.read("restart_lookback_s", o.failure.restart_lookback_s);
  fail.read("max_init_accel_deviation", o.failure.max_init_accel_deviation);
  if (!(o.failure.restart_lookback_s >= 0.0) || !std::isfinite(o.failure.restart_lookback_s)) {
    throw ConfigError(path, "estimator.failure.restart_lookback_s", "must be a finite number >= 0");
  }
  fail.finish();
  est.finish();
  Section imu = top.section("imu");
  imu.read("accel_noise_density", o.imu_noise.accel_noise_density);
  imu.read("gyro_noise_density", o.imu_noise.gyro_noise_density);
  imu.read("accel_random_walk", o.imu_noise.accel_random_walk);
  imu.read("gyro_random_walk", o.imu_noise.gyro_random_walk);
  imu.read("accel_noise_inflation", o.accel_noise_inflation);
  imu.read("gyro_noise_inflation", o.gyro_noise_inflation);
  requireFinitePositive(path, {{"imu.accel_noise_inflation", o.accel_noise_inflation},
                               {"imu.gyro_noise_inflation", o.gyro_noise_inflation}});
  imu.read("max_sample_gap_s", o.imu_noise.max_sample_gap_s);
  imu.read("gap_accel_sigma", o.imu_noise.gap_accel_sigma);
  imu.read("gap_gyro_sigma", o.imu_noise.gap_gyro_sigma);
  imu.finish();
  Section tr = top.section("tracker");
  tr.read("max_cnt", t.max_cnt);
  tr.read("min_dist", t.min_dist);
  tr.read("quality_level", t.quality_level);
  tr.read("block_size", t.block_size);
  tr.read("pyramid_levels", t.pyramid_levels);
  tr.read("window_size", t.window_size);
  tr.read("flow_back", t.flow_back);
  tr.read("flow_back_threshold", t.flow_back_threshold);
  tr.read("ransac", t.ransac);
  tr.read("F_threshold", t.F_threshold);
  tr.read("equalize", t.equalize);
  tr.read("stereo_track", t.stereo_track);
  tr.read("stereo_max_vertical_px", t.stereo_max_vertical_px);
  tr.read("detect_frozen", t.detect_frozen);
  tr.read("max_track_gap_s", t.max_track_gap_s);
  if (!(t.max_track_gap_s > 0.0) || !std::isfinite(t.max_track_gap_s)) {
    throw ConfigError(path, "tracker.max_track_gap_s", "must be a finite number > 0");
  }
  tr.finish();
  loadLegs(top.section("legs"), path, o.legs, config.contact);
  Section pipe = top.section("pipeline");
  pipe.read("threaded", config.pipeline.threaded);
  pipe.finish();
  top.finish();
  if (o.window_size < 2) throw ConfigError(path, "estimator.window_size", "must be >= 2");
}

/// Keys of VINS-Fusion configs that have no meaning here (ROS topics, outputs, calibration files
/// read from the dataset instead, loop closure, threads).
const std::set<std::string>& ignoredVinsKeys() {
  static const std::set<std::string> kKeys{"imu",
                                           "num_of_cam",
                                           "imu_topic",
                                           "image0_topic",
                                           "image1_topic",
                                           "output_path",
                                           "cam0_calib",
                                           "cam1_calib",
                                           "image_width",
                                           "image_height",
                                           "multiple_thread",
                                           "show_track",
                                           "freq",
                                           "load_previous_pose_graph",
                                           "pose_graph_save_path",
                                           "save_image",
                                           "use_imu",
                                           "focal_length",
                                           "loop_closure",
                                           "fast_relocalization",
                                           "pose_graph_result_path"};
  return kKeys;
}

/// A VINS-Fusion config's acc_n, gyr_n, acc_w, gyr_w are already the tuned (inflated) densities,
/// so they replace the dataset's values and switch our inflation off.
void setVinsImuNoise(estimator::EstimatorOptions& o, double& density, double value) {
  density = value;
  o.accel_noise_inflation = 1.0;
  o.gyro_noise_inflation = 1.0;
}

/// A VINS-Fusion config (OpenCV's YAML dialect, read by yaml-cpp): the keys walk-vio knows are
/// applied, its ROS and output keys ignored, any other key is a ConfigError.
void loadVins(const std::string& path, Config& config) {
  estimator::EstimatorOptions& o = config.estimator;
  vision::TrackerOptions& t = config.tracker;
  const YAML::Node root = io::loadOpenCvYaml(path);
  const auto number = [&](const YAML::Node& n, const std::string& key) {
    double value = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, value)) {
      throw ConfigError(path, key, "expected a number");
    }
    if (!std::isfinite(value)) throw ConfigError(path, key, "expected a finite number");
    return value;
  };
  // A count or pixel distance: a whole number in int's range (the cast of anything else is UB).
  const auto integer = [&](const YAML::Node& n, const std::string& key) {
    const double value = number(n, key);
    if (value != std::floor(value) || value < std::numeric_limits<int>::min() ||
        value > std::numeric_limits<int>::max()) {
      throw ConfigError(path, key, "expected a whole number in int range");
    }
    return static_cast<int>(value);
  };
  // An !!opencv-matrix {rows: 4, cols: 4, dt: d, data: [16 numbers]} holding a rigid transform
  // (the tolerance is loose: VINS-Fusion's configs print rotations to a few digits).
  const auto matrix = [&](const YAML::Node& n, const std::string& key) {
    if (!n.IsMap() || !n["rows"] || !n["cols"] || integer(n["rows"], key + ".rows") != 4 ||
        integer(n["cols"], key + ".cols") != 4) {
      throw ConfigError(path, key, "expected a 4x4 opencv-matrix");
    }
    const YAML::Node data = n["data"];
    if (!data || !data.IsSequence() || data.size() != 16) {
      throw ConfigError(path, key, "not a valid opencv-matrix: expected data: [16 numbers]");
    }
    Eigen::Matrix4d T;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        T(r, c) = number(data[static_cast<std::size_t>(4 * r + c)], key + ".data");
      }
    }
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3 || R.determinant() < 0.0) {
      throw ConfigError(path, key, "not a rigid transform (rotation not orthonormal)");
    }
    return Se3(R, Eigen::Vector3d(T.topRightCorner<3, 1>()));
  };
  for (const auto& entry : root) {
    const std::string key = io::yamlKeyName(entry.first, path, "");
    const YAML::Node& n = entry.second;
    if (ignoredVinsKeys().count(key)) continue;
    if (key == "max_cnt")
      t.max_cnt = integer(n, key);
    else if (key == "min_dist")
      t.min_dist = integer(n, key);
    else if (key == "F_threshold")
      t.F_threshold = number(n, key);
    else if (key == "flow_back")
      t.flow_back = number(n, key) != 0.0;
    else if (key == "equalize")
      t.equalize = number(n, key) != 0.0;
    else if (key == "max_solver_time")
      o.solver.max_solver_time_s = number(n, key);
    else if (key == "max_num_iterations")
      o.solver.max_num_iterations = integer(n, key);
    else if (key == "keyframe_parallax")
      o.keyframe.min_parallax_px = number(n, key);
    else if (key == "acc_n")
      setVinsImuNoise(o, o.imu_noise.accel_noise_density, number(n, key));
    else if (key == "gyr_n")
      setVinsImuNoise(o, o.imu_noise.gyro_noise_density, number(n, key));
    else if (key == "acc_w")
      setVinsImuNoise(o, o.imu_noise.accel_random_walk, number(n, key));
    else if (key == "gyr_w")
      setVinsImuNoise(o, o.imu_noise.gyro_random_walk, number(n, key));
    else if (key == "g_norm")
      o.gravity_m_s2 = number(n, key);
    else if (key == "estimate_extrinsic")
      o.estimate_extrinsics = number(n, key) != 0.0;
    else if (key == "estimate_td")
      o.estimate_td = number(n, key) != 0.0;
    else if (key == "td")
      o.td_s = number(n, key);
    else if (key == "body_T_cam0")
      o.T_body_cam0 = matrix(n, key);
    else if (key == "body_T_cam1")
      o.T_body_cam1 = matrix(n, key);
    else {
      throw ConfigError(path, key, "unknown key (not a VINS-Fusion setting walk-vio knows)");
    }
  }
}

}  // namespace

bool isVinsConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, "cannot open file");
  std::string first;
  std::getline(in, first);
  return first.rfind("%YAML", 0) == 0;
}

Config loadConfig(const std::string& path, const Config& base) {
  Config config = base;
  if (isVinsConfig(path)) {
    loadVins(path, config);
  } else {
    loadOurs(path, config);
  }
  return config;
}

}  // namespace walkvio::odometry
