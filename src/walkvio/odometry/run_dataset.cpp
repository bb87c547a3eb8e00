#include "walkvio/odometry/run_dataset.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <memory>
#include <optional>
#include <vector>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/core/stopwatch.hpp"
#include "walkvio/legs/contact_detector.hpp"
#include "walkvio/odometry/config_loader.hpp"
#include "walkvio/odometry/frame_prefetcher.hpp"

namespace walkvio::odometry {

namespace fs = std::filesystem;

namespace {

/// Legs of a run: kinematics and the time-ordered joint and contact streams.
struct LegInputs {
  std::shared_ptr<const legs::LegKinematics> kinematics;
  std::vector<JointState> joints;
  std::vector<ContactState> contacts;
};

LegInputs legInputs(const LegSource& source, const legs::ContactOptions& contact_options) {
  LegInputs inputs;
  inputs.kinematics = std::make_shared<const legs::LegKinematics>(source.robot);
  inputs.joints = source.joints;
  if (contact_options.source == legs::ContactSource::kFlags && !source.contacts.empty()) {
    inputs.contacts = source.contacts;
  } else if (!source.forces.empty()) {
    legs::ContactOptions o = contact_options;
    if (o.source == legs::ContactSource::kFlags) {
      log::info("{}: no contact flags, contact from foot forces", source.origin);
      o.source = legs::ContactSource::kForce;
    }
    inputs.contacts = legs::detectContacts(source.forces, o);
  } else {
    throw InvalidArgument(source.origin + ": no foot forces to detect contacts from");
  }
  if (inputs.joints.empty()) throw InvalidArgument(source.origin + ": no joint states");
  return inputs;
}

/// The IMU noise of the data unless it is missing or zero (noise-free simulations).
void applyImuNoise(const MeasurementSource& source, estimator::EstimatorOptions& options) {
  if (!source.imu_noise) return;
  const imu::ImuNoise& noise = *source.imu_noise;
  if (!(noise.accel_noise_density > 0.0) || !(noise.gyro_noise_density > 0.0) ||
      !(noise.accel_random_walk > 0.0) || !(noise.gyro_random_walk > 0.0)) {
    log::warn("{}: zero IMU noise densities; using the defaults instead", source.imu_noise_origin);
    return;
  }
  options.imu_noise = noise;
}

/// Throws unless the source has the cameras and legs the mode needs.
void requireModeInputs(const MeasurementSource& source, RunMode mode) {
  if (!source.cameras && mode != RunMode::kLegInertial) {
    throw InvalidArgument(source.name + ": no cameras; mode " + toString(mode) +
                          " needs them (use --mode leg-inertial)");
  }
  if (usesLegs(mode) && !source.legs) {
    throw InvalidArgument(source.name + ": mode " + toString(mode) +
                          " needs leg data, this source has none");
  }
}

/// The readers' text tables (364 MB for the 240001 rows of a 10-minute joint_states.csv) are
/// freed by now, but glibc keeps the pages: hand them back before the run instead of carrying
/// the loading peak as resident memory to the end.
void releaseFreedMemory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

/// The stamps of the window frames: the stereo frames', or for leg-inertial a fixed clock at
/// `frame_rate_hz` over the IMU's time span.
std::vector<TimeNs> frameStamps(const MeasurementSource& source, bool use_cameras,
                                double frame_rate_hz) {
  std::vector<TimeNs> stamps;
  if (use_cameras) {
    stamps = source.frame_stamps;
    if (stamps.empty() || !source.load_frame) {
      throw InvalidArgument(source.frames_origin + ": no stereo images");
    }
    return stamps;
  }
  const std::vector<ImuSample>& imu = source.imu;
  const TimeNs period = secondsToNs(1.0 / frame_rate_hz);
  for (TimeNs t = imu.front().t_ns + period; t <= imu.back().t_ns; t += period) {
    stamps.push_back(t);
  }
  if (stamps.empty()) throw ParseError(source.imu_origin, "too short");
  return stamps;
}

/// A stereo pipeline with the source's cameras, or (leg-inertial) one without images.
std::unique_ptr<VioPipeline> makePipeline(const MeasurementSource& source, const Config& config,
                                          bool use_cameras) {
  if (!use_cameras) return std::make_unique<VioPipeline>(config.estimator, config.pipeline);
  return std::make_unique<VioPipeline>(
      config.estimator, config.tracker, vision::CameraModel(source.cameras->cam0.intrinsics),
      vision::CameraModel(source.cameras->cam1.intrinsics), config.pipeline);
}

/// Feeds the IMU, joint and contact streams into the pipeline merged by stamp; at equal stamps
/// IMU before joints before contacts (and all of them before a frame at that stamp).
class StreamMerger {
 public:
  StreamMerger(const std::vector<ImuSample>& imu, const LegInputs& legs, VioPipeline& pipeline)
      : imu_(imu), legs_(legs), pipeline_(pipeline) {}

  /// Every sample not yet fed with a stamp <= t.
  void feedUntil(TimeNs t) {
    constexpr TimeNs kNever = std::numeric_limits<TimeNs>::max();
    for (;;) {
      const TimeNs ti = k_imu_ < imu_.size() ? imu_[k_imu_].t_ns : kNever;
      const TimeNs tj = k_joint_ < legs_.joints.size() ? legs_.joints[k_joint_].t_ns : kNever;
      const TimeNs tc =
          k_contact_ < legs_.contacts.size() ? legs_.contacts[k_contact_].t_ns : kNever;
      const TimeNs next = std::min({ti, tj, tc});
      if (next > t) return;
      if (ti == next) {
        pipeline_.addImu(imu_[k_imu_++]);
      } else if (tj == next) {
        pipeline_.addJoints(legs_.joints[k_joint_++]);
      } else {
        pipeline_.addContact(legs_.contacts[k_contact_++]);
      }
    }
  }

 private:
  const std::vector<ImuSample>& imu_;
  const LegInputs& legs_;
  VioPipeline& pipeline_;
  std::size_t k_imu_ = 0, k_joint_ = 0, k_contact_ = 0;
};

/// Feeds the frames up to request.max_seconds after the first (all when 0), each after the
/// samples up to its stamp, reporting progress. Returns the stamp of the last frame fed.
TimeNs feedFrames(const MeasurementSource& source, const RunRequest& request, bool use_cameras,
                  const std::vector<TimeNs>& frame_stamps, StreamMerger& merger,
                  VioPipeline& pipeline) {
  const TimeNs t_start = frame_stamps.front();
  const TimeNs t_end =
      request.max_seconds > 0 ? t_start + secondsToNs(request.max_seconds) : frame_stamps.back();
  std::size_t num_frames = 0;
  while (num_frames < frame_stamps.size() && frame_stamps[num_frames] <= t_end) ++num_frames;
  std::optional<FramePrefetcher> prefetcher;
  if (use_cameras && request.prefetch_frames > 0) {
    prefetcher.emplace(source.load_frame, 0, num_frames, request.prefetch_frames);
  }
  TimeNs t_last = t_start;
  for (std::size_t f = 0; f < num_frames; ++f) {
    const TimeNs t = frame_stamps[f];
    merger.feedUntil(t);
    if (use_cameras) {
      const StereoPair pair = prefetcher ? prefetcher->next() : source.load_frame(f);
      pipeline.addStereo(t, pair.first, pair.second);
    } else {
      pipeline.addBlindFrame(t);
    }
    t_last = t;
    if (request.on_progress) {
      request.on_progress(static_cast<double>(t - t_start) /
                          static_cast<double>(std::max<TimeNs>(1, t_end - t_start)));
    }
  }
  return t_last;
}

}  // namespace

Config runConfig(const MeasurementSource& source, const RunRequest& request) {
  Config config;
  estimator::EstimatorOptions& options = config.estimator;
  if (source.cameras && usesCameras(request.mode)) {
    options.T_body_cam0 = *source.cameras->cam0.T_body_cam;
    options.T_body_cam1 = *source.cameras->cam1.T_body_cam;
    options.focal_length_px = source.cameras->cam0.intrinsics.fx;
  }
  applyImuNoise(source, options);
  if (!request.config.empty()) {
    const Config from_data = config;
    config = loadConfig(request.config, from_data);
    if (config.estimator.T_body_cam0.matrix() != from_data.estimator.T_body_cam0.matrix() ||
        config.estimator.T_body_cam1.matrix() != from_data.estimator.T_body_cam1.matrix()) {
      log::info("{}: camera extrinsics taken from the config, not the dataset", request.config);
    }
  }
  applyMode(request.mode, config);
  if (request.threaded) config.pipeline.threaded = true;
  if (usesLegs(request.mode) && source.legs) {
    const LegSource& legs = *source.legs;
    options.legs.encoder_noise_rad = legs.encoder_noise_rad && *legs.encoder_noise_rad > 0.0
                                         ? *legs.encoder_noise_rad
                                         : legs.robot.encoder_noise_rad;
  }
  return config;
}

RunOutput runMeasurements(const MeasurementSource& source, const RunRequest& request) {
  requireModeInputs(source, request.mode);
  const bool use_cameras = source.cameras.has_value() && request.mode != RunMode::kLegInertial;
  const Config config = runConfig(source, request);
  if (source.imu.empty()) throw InvalidArgument(source.imu_origin + ": no IMU samples");
  LegInputs legs_in;
  if (usesLegs(request.mode)) legs_in = legInputs(*source.legs, config.contact);
  releaseFreedMemory();

  const std::vector<TimeNs> frame_stamps =
      frameStamps(source, use_cameras, config.estimator.legs.frame_rate_hz);
  const std::unique_ptr<VioPipeline> pipeline = makePipeline(source, config, use_cameras);
  if (legs_in.kinematics) pipeline->setLegKinematics(legs_in.kinematics);

  RunOutput output;
  pipeline->setFrameCallback([&output](const odometry::PipelineFrame& f) {
    if (f.result.status == estimator::EstimatorStatus::kReset) ++output.resets;
    if (f.result.state) output.trajectory.push_back({f.result.t_ns, f.result.state->T_world_body});
    output.frames.push_back(f);
  });

  const Stopwatch wall_time;
  StreamMerger merger(source.imu, legs_in, *pipeline);
  const TimeNs t_start = frame_stamps.front();
  const TimeNs t_last = feedFrames(source, request, use_cameras, frame_stamps, merger, *pipeline);
  merger.feedUntil(t_last + secondsToNs(config.estimator.legs.wait_for_data_s) + 100'000'000);
  pipeline->flush();
  output.wall_s = wall_time.elapsedS();
  output.data_s = nsToSeconds(t_last - t_start);
  return output;
}

RunOutput runDataset(const RunRequest& request) {
  const fs::path mav0 = mav0Folder(request.dataset);
  const bool has_cameras = fs::exists(mav0 / "cam0" / "data.csv");
  if (!has_cameras && request.mode != RunMode::kLegInertial) {
    throw InvalidArgument(mav0.string() + ": no cameras (mav0/cam0/data.csv); mode " +
                          toString(request.mode) + " needs them (use --mode leg-inertial)");
  }
  if (usesLegs(request.mode) && !fs::is_directory(mav0 / "leg0")) {
    throw InvalidArgument(mav0.string() + ": mode " + toString(request.mode) +
                          " needs leg data (mav0/leg0/), this dataset has none");
  }
  SourceOptions options;
  options.cameras = has_cameras && request.mode != RunMode::kLegInertial;
  options.legs = usesLegs(request.mode);
  options.robot_config = request.robot_config;
  options.data_dir = request.data_dir;
  return runMeasurements(readDatasetFolder(request.dataset, options), request);
}

}  // namespace walkvio::odometry
