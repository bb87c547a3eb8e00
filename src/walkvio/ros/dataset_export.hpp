#pragma once
// Between bags and dataset folders (`walkvio convert`): a measurement source written in the
// dataset layout of docs/sim.md, and the calibration files of a dataset copied into a
// calibration folder (the same layout, sensor files only) that a ros config points at.

#include <string>
#include <vector>

#include "walkvio/core/types.hpp"
#include "walkvio/odometry/run_dataset.hpp"

namespace walkvio::ros {

/// Copies mav0's cam0/sensor.yaml, cam1/sensor.yaml, imu0/sensor.yaml, leg0/sensor.yaml and
/// body.yaml (those that exist) byte for byte into calib_dir. Throws Error naming a file that
/// cannot be copied.
void copyCalibration(const std::string& mav0_dir, const std::string& calib_dir);

/// Writes <seq_dir>/mav0/: imu0, cam0/cam1 (PNG), leg0 (joint_states, foot_forces, contacts),
/// state_groundtruth_estimate0 (pose and velocity; biases 0) and the sensor files: copied from
/// calibration_dir where it has them, else written from the source (cameras, IMU noise).
/// Throws Error naming a file that cannot be written.
void writeDatasetFolder(const std::string& seq_dir, const odometry::MeasurementSource& source,
                        const std::vector<GroundTruthState>& ground_truth,
                        const std::string& calibration_dir);

}  // namespace walkvio::ros
