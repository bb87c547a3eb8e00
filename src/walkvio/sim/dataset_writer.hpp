#pragma once
// Writes a generated sequence in the dataset layout (EuRoC/ASL + leg0 +
// body.yaml) by consuming the generator's SimStream, so the files hold exactly the measurements
// the stream gives to an estimator in memory:
//
//   <seq>/mav0/cam0/data.csv, data/<ns>.png (mono8), sensor.yaml      (absent without images)
//   <seq>/mav0/cam1/...                                                (same stamps as cam0)
//   <seq>/mav0/imu0/data.csv, sensor.yaml
//   <seq>/mav0/leg0/joint_states.csv, contacts.csv, foot_forces.csv, sensor.yaml
//   <seq>/mav0/state_groundtruth_estimate0/data.csv, sensor.yaml      (EuRoC's 17 columns)
//   <seq>/mav0/body.yaml   T_body_cam0, T_body_cam1, T_body_base, every setting and the seed
//
// Numbers are written as the shortest text that reads back to the same double (std::to_chars,
// locale independent); stamps are integer nanoseconds.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "walkvio/sim/generator.hpp"

namespace walkvio::sim {

/// A config file the sequence was made from, copied (parsed and re-emitted) into body.yaml.
struct SourceFile {
  std::string role;  ///< "motion_profile", "robot", "sensors", ...
  std::string path;
};

struct DatasetWriteOptions {
  int png_compression = 1;          ///< cv::IMWRITE_PNG_COMPRESSION, 0..9
  std::vector<SourceFile> sources;  ///< recorded in body.yaml under `sources`
  /// Called with the fraction of the run written, whenever it has grown by >= 1 %.
  std::function<void(double)> progress;
};

/// What was written.
struct DatasetWriteSummary {
  std::size_t num_frames = 0;
  std::size_t num_imu = 0;
  std::size_t num_joint_states = 0;
  std::size_t num_ground_truth = 0;
};

/// Writes the sequence into seq_dir (created if needed; existing files are overwritten).
/// Throws walkvio::Error naming the file that cannot be written.
DatasetWriteSummary writeDataset(const sim::Generator& generator,
                                 const std::filesystem::path& seq_dir,
                                 const DatasetWriteOptions& options = {});

}  // namespace walkvio::sim
