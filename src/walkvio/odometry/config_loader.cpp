#include "walkvio/odometry/config_loader.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "walkvio/core/errors.hpp"
#include "walkvio/io/yaml_reader.hpp"

namespace walkvio::odometry {

using io::YamlNode;

namespace {

// ---- our format ---------------------------------------------------------------------------

/// One key of a section of our format and the member it sets (each key is named once, here).
struct Key {
  const char* name;
  std::variant<int*, double*, bool*, std::string*> member;
};

/// The map `section` (absent, or null with a warning: every member keeps its value): each key
/// of `keys` read into its member; any key outside `keys` and `sub_sections` is a ConfigError.
void readKeys(const YamlNode& section, const std::vector<Key>& keys,
              const std::vector<std::string>& sub_sections = {}) {
  if (section.absentOrUnknown()) return;
  section.requireMap();
  std::vector<std::string> allowed = sub_sections;
  for (const Key& k : keys) allowed.emplace_back(k.name);
  section.allowOnly(allowed);
  for (const Key& k : keys) {
    std::visit([&](auto* member) { section.read(k.name, *member); }, k.member);
  }
}

/// Each value must be > 0 (finite: the reader rejects .nan and .inf).
void requirePositive(const YamlNode& section,
                     std::initializer_list<std::pair<const char*, double>> keyed) {
  for (const auto& [name, value] : keyed) {
    if (!(value > 0.0)) section.failKey(name, "must be a finite number > 0");
  }
}

std::string lossName(estimator::RobustLoss loss) {
  switch (loss) {
    case estimator::RobustLoss::kNone:
      return "none";
    case estimator::RobustLoss::kHuber:
      return "huber";
    default:
      return "cauchy";
  }
}

estimator::RobustLoss lossFromName(const YamlNode& legs, const std::string& name) {
  if (name == "none") return estimator::RobustLoss::kNone;
  if (name == "huber") return estimator::RobustLoss::kHuber;
  if (name == "cauchy") return estimator::RobustLoss::kCauchy;
  legs.failKey("loss", "'" + name + "' is not none, huber or cauchy");
}

/// legs.adaptive: the adaptive leg weight Gamma (gamma_form, its reference eigenvalue and clamp).
void loadAdaptiveWeight(const YamlNode& node, estimator::AdaptiveWeightOptions& a) {
  std::string form = estimator::toString(a.form);
  readKeys(node, {{"gamma_form", &form},
                  {"lambda_ref_px2", &a.lambda_ref_px2},
                  {"gamma_min", &a.gamma_min},
                  {"gamma_max", &a.gamma_max},
                  {"min_frames", &a.min_frames}});
  const auto parsed = estimator::gammaFormFromString(form);
  if (!parsed) node.failKey("gamma_form", "'" + form + "' is not paper, principal or isotropic");
  a.form = *parsed;
  if (!(a.lambda_ref_px2 > 0.0)) node.failKey("lambda_ref_px2", "must be > 0");
  if (!(a.gamma_min > 0.0) || !(a.gamma_max >= a.gamma_min)) {
    node.failKey("gamma_min", "need 0 < gamma_min <= gamma_max");
  }
}

/// legs.contact: the contact detector (source and its thresholds).
void loadContact(const YamlNode& node, legs::ContactOptions& co) {
  std::string source = legs::toString(co.source);
  readKeys(node, {{"source", &source},
                  {"force_on_N", &co.force_on_N},
                  {"force_off_N", &co.force_off_N},
                  {"min_hold_s", &co.min_hold_s},
                  {"force_mid_N", &co.force_mid_N},
                  {"force_scale_N", &co.force_scale_N},
                  {"probability_threshold", &co.probability_threshold},
                  {"probability_band", &co.probability_band},
                  {"kinematic_weight", &co.kinematic_weight},
                  {"kinematic_sigma_m_s", &co.kinematic_sigma_m_s}});
  try {
    co.source = legs::contactSourceFromString(source);
  } catch (const InvalidArgument& e) {
    node.failKey("source", e.what());
  }
  if (co.force_off_N > co.force_on_N) node.failKey("force_off_N", "must not exceed force_on_N");
}

/// legs: the leg kinematic factor, its robust loss and gate, and the sub-sections.
void loadLegs(const YamlNode& node, estimator::LegOptions& l, legs::ContactOptions& co) {
  std::string loss = lossName(l.loss);
  readKeys(node,
           {{"weight", &l.weight},
            {"leg_inertial_weight", &l.leg_inertial_weight},
            {"foot_sigma_m", &l.foot_sigma_m},
            {"slip_sigma_m_s", &l.slip_sigma_m_s},
            {"loss", &loss},
            {"loss_scale", &l.loss_scale},
            {"gate", &l.gate},
            {"gate_chi2", &l.gate_chi2},
            {"max_sample_gap_s", &l.max_sample_gap_s},
            {"wait_for_data_s", &l.wait_for_data_s},
            {"joint_smoothing_s", &l.joint_smoothing_s},
            {"frame_rate_hz", &l.frame_rate_hz}},
           {"adaptive", "contact"});
  requirePositive(node, {{"weight", l.weight}, {"leg_inertial_weight", l.leg_inertial_weight}});
  l.loss = lossFromName(node, loss);
  if (!(l.joint_smoothing_s >= 0.0 && l.joint_smoothing_s <= 0.1)) {
    node.failKey("joint_smoothing_s", "must be in [0, 0.1] s");
  }
  if (!(l.frame_rate_hz > 0.0)) node.failKey("frame_rate_hz", "must be > 0");
  loadAdaptiveWeight(node.child("adaptive"), l.adaptive_weight);
  loadContact(node.child("contact"), co);
}

/// estimator.solver: the sliding-window solver and its backend (walkvio or ceres).
void loadSolver(const YamlNode& node, estimator::SolverOptions& s) {
  std::string backend = s.backend == estimator::WindowSolverBackend::kCeres ? "ceres" : "walkvio";
  readKeys(node, {{"max_num_iterations", &s.max_num_iterations},
                  {"max_solver_time_s", &s.max_solver_time_s},
                  {"reprojection_huber_px", &s.reprojection_huber_px},
                  {"reprojection_sigma_px", &s.reprojection_sigma_px},
                  {"function_tolerance", &s.function_tolerance},
                  {"backend", &backend}});
  if (backend == "walkvio") {
    s.backend = estimator::WindowSolverBackend::kOwn;
  } else if (backend == "ceres") {
    s.backend = estimator::WindowSolverBackend::kCeres;
  } else {
    node.failKey("backend", "'" + backend + "' is not walkvio or ceres");
  }
}

/// estimator.failure: failure detection and recovery.
void loadFailure(const YamlNode& node, estimator::FailureOptions& f) {
  readKeys(node, {{"enabled", &f.enabled},
                  {"max_accel_bias", &f.max_accel_bias},
                  {"max_gyro_bias", &f.max_gyro_bias},
                  {"max_position_jump_m", &f.max_position_jump_m},
                  {"max_speed_m_s", &f.max_speed_m_s},
                  {"max_rotation_jump_deg", &f.max_rotation_jump_deg},
                  {"min_tracked_features", &f.min_tracked_features},
                  {"lost_frames", &f.lost_frames},
                  {"leg_fallback", &f.leg_fallback},
                  {"restart_lookback_s", &f.restart_lookback_s},
                  {"max_init_accel_deviation", &f.max_init_accel_deviation}});
  if (!(f.restart_lookback_s >= 0.0)) {
    node.failKey("restart_lookback_s", "must be a finite number >= 0");
  }
}

/// estimator: the window and its sub-sections solver, keyframe and failure.
void loadEstimator(const YamlNode& node, estimator::EstimatorOptions& o) {
  readKeys(node,
           {{"window_size", &o.window_size},
            {"gravity_m_s2", &o.gravity_m_s2},
            {"use_imu", &o.use_imu},
            {"estimate_extrinsics", &o.estimate_extrinsics},
            {"estimate_td", &o.estimate_td},
            {"td_s", &o.td_s},
            {"max_td_change_s", &o.max_td_change_s},
            {"min_observations", &o.min_observations},
            {"outlier_reprojection_px", &o.outlier_reprojection_px},
            {"max_depth_m", &o.max_depth_m},
            {"initial_accel_bias_sigma", &o.initial_accel_bias_sigma},
            {"initial_gyro_bias_sigma", &o.initial_gyro_bias_sigma},
            {"repropagate_accel_bias", &o.repropagate_accel_bias},
            {"repropagate_gyro_bias", &o.repropagate_gyro_bias}},
           {"solver", "keyframe", "failure"});
  loadSolver(node.child("solver"), o.solver);
  readKeys(node.child("keyframe"), {{"min_parallax_px", &o.keyframe.min_parallax_px},
                                    {"min_tracked", &o.keyframe.min_tracked},
                                    {"min_long_tracks", &o.keyframe.min_long_tracks}});
  loadFailure(node.child("failure"), o.failure);
  if (o.window_size < 2) node.failKey("window_size", "must be >= 2");
}

/// imu: the noise densities (over the dataset's) and our inflation of them.
void loadImu(const YamlNode& node, estimator::EstimatorOptions& o) {
  readKeys(node, {{"accel_noise_density", &o.imu_noise.accel_noise_density},
                  {"gyro_noise_density", &o.imu_noise.gyro_noise_density},
                  {"accel_random_walk", &o.imu_noise.accel_random_walk},
                  {"gyro_random_walk", &o.imu_noise.gyro_random_walk},
                  {"accel_noise_inflation", &o.accel_noise_inflation},
                  {"gyro_noise_inflation", &o.gyro_noise_inflation},
                  {"max_sample_gap_s", &o.imu_noise.max_sample_gap_s},
                  {"gap_accel_sigma", &o.imu_noise.gap_accel_sigma},
                  {"gap_gyro_sigma", &o.imu_noise.gap_gyro_sigma}});
  requirePositive(node, {{"accel_noise_inflation", o.accel_noise_inflation},
                         {"gyro_noise_inflation", o.gyro_noise_inflation}});
}

/// tracker: the visual front end.
void loadTracker(const YamlNode& node, vision::TrackerOptions& t) {
  readKeys(node, {{"max_cnt", &t.max_cnt},
                  {"min_dist", &t.min_dist},
                  {"quality_level", &t.quality_level},
                  {"block_size", &t.block_size},
                  {"pyramid_levels", &t.pyramid_levels},
                  {"window_size", &t.window_size},
                  {"flow_back", &t.flow_back},
                  {"flow_back_threshold", &t.flow_back_threshold},
                  {"ransac", &t.ransac},
                  {"F_threshold", &t.F_threshold},
                  {"equalize", &t.equalize},
                  {"stereo_track", &t.stereo_track},
                  {"stereo_max_vertical_px", &t.stereo_max_vertical_px},
                  {"detect_frozen", &t.detect_frozen},
                  {"max_track_gap_s", &t.max_track_gap_s}});
  requirePositive(node, {{"max_track_gap_s", t.max_track_gap_s}});
}

/// Our format. An empty file (a null document) keeps every value.
void loadOurs(const std::string& path, Config& config) {
  const YamlNode root = YamlNode::loadFile(path);
  if (!root.present() || root.isNull()) return;
  root.requireMap();
  root.allowOnly({"estimator", "imu", "tracker", "legs", "pipeline"});
  loadEstimator(root.child("estimator"), config.estimator);
  loadImu(root.child("imu"), config.estimator);
  loadTracker(root.child("tracker"), config.tracker);
  loadLegs(root.child("legs"), config.estimator.legs, config.contact);
  readKeys(root.child("pipeline"), {{"threaded", &config.pipeline.threaded}});
}

// ---- VINS-Fusion's format -----------------------------------------------------------------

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

/// VINS-Fusion writes flags, counts and pixel distances as numbers.
double vinsNumber(const YamlNode& n) { return n.as<double>(); }

bool vinsFlag(const YamlNode& n) { return vinsNumber(n) != 0.0; }

/// A count or pixel distance: a whole number in int's range (the cast of anything else is UB).
int vinsInteger(const YamlNode& n) {
  const double value = vinsNumber(n);
  if (value != std::floor(value) || value < std::numeric_limits<int>::min() ||
      value > std::numeric_limits<int>::max()) {
    n.fail("expected a whole number in int range");
  }
  return static_cast<int>(value);
}

/// An !!opencv-matrix {rows: 4, cols: 4, dt: d, data: [16 numbers]} holding a rigid transform
/// (the tolerance is loose: VINS-Fusion's configs print rotations to a few digits).
Se3 vinsTransform(const YamlNode& n) {
  if (!n.isMap() || !n.has("rows") || !n.has("cols") || vinsInteger(n.child("rows")) != 4 ||
      vinsInteger(n.child("cols")) != 4) {
    n.fail("expected a 4x4 opencv-matrix");
  }
  const YamlNode data = n.child("data");
  if (!data.isSequence() || data.size() != 16) {
    n.fail("not a valid opencv-matrix: expected data: [16 numbers]");
  }
  const auto T = data.as<Eigen::Matrix4d>();
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3 || R.determinant() < 0.0) {
    n.fail("not a rigid transform (rotation not orthonormal)");
  }
  return Se3(R, Eigen::Vector3d(T.topRightCorner<3, 1>()));
}

using VinsSetter = std::function<void(const YamlNode&)>;

/// The VINS-Fusion keys walk-vio applies, each with what it sets. VINS-Fusion's acc_n, gyr_n,
/// acc_w, gyr_w are already the tuned (inflated) densities, so they replace the dataset's values
/// and switch our inflation off.
std::vector<std::pair<std::string, VinsSetter>> vinsKeys(Config& config) {
  estimator::EstimatorOptions& o = config.estimator;
  vision::TrackerOptions& t = config.tracker;
  const auto density = [&o](double& member) {
    return [&o, &member](const YamlNode& n) {
      member = vinsNumber(n);
      o.accel_noise_inflation = 1.0;
      o.gyro_noise_inflation = 1.0;
    };
  };
  return {
      {"max_cnt", [&t](const YamlNode& n) { t.max_cnt = vinsInteger(n); }},
      {"min_dist", [&t](const YamlNode& n) { t.min_dist = vinsInteger(n); }},
      {"F_threshold", [&t](const YamlNode& n) { t.F_threshold = vinsNumber(n); }},
      {"flow_back", [&t](const YamlNode& n) { t.flow_back = vinsFlag(n); }},
      {"equalize", [&t](const YamlNode& n) { t.equalize = vinsFlag(n); }},
      {"max_solver_time", [&o](const YamlNode& n) { o.solver.max_solver_time_s = vinsNumber(n); }},
      {"max_num_iterations",
       [&o](const YamlNode& n) { o.solver.max_num_iterations = vinsInteger(n); }},
      {"keyframe_parallax",
       [&o](const YamlNode& n) { o.keyframe.min_parallax_px = vinsNumber(n); }},
      {"acc_n", density(o.imu_noise.accel_noise_density)},
      {"gyr_n", density(o.imu_noise.gyro_noise_density)},
      {"acc_w", density(o.imu_noise.accel_random_walk)},
      {"gyr_w", density(o.imu_noise.gyro_random_walk)},
      {"g_norm", [&o](const YamlNode& n) { o.gravity_m_s2 = vinsNumber(n); }},
      {"estimate_extrinsic", [&o](const YamlNode& n) { o.estimate_extrinsics = vinsFlag(n); }},
      {"estimate_td", [&o](const YamlNode& n) { o.estimate_td = vinsFlag(n); }},
      {"td", [&o](const YamlNode& n) { o.td_s = vinsNumber(n); }},
      {"body_T_cam0", [&o](const YamlNode& n) { o.T_body_cam0 = vinsTransform(n); }},
      {"body_T_cam1", [&o](const YamlNode& n) { o.T_body_cam1 = vinsTransform(n); }},
  };
}

/// A VINS-Fusion config (OpenCV's YAML dialect, read by yaml-cpp): the keys walk-vio knows are
/// applied (null: the value stays, with a warning), its ROS and output keys ignored, any other
/// key is a ConfigError.
void loadVins(const std::string& path, Config& config) {
  const YamlNode root = YamlNode::loadOpenCvFile(path);
  const auto keys = vinsKeys(config);
  for (const auto& [name, value] : root.entries()) {
    if (ignoredVinsKeys().count(name)) continue;
    auto it = keys.begin();
    while (it != keys.end() && it->first != name) ++it;
    if (it == keys.end()) {
      root.failKey(name, "unknown key (not a VINS-Fusion setting walk-vio knows)");
    }
    if (!value.absentOrUnknown()) it->second(value);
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
