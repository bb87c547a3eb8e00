#pragma once
// EuRoC IMU data: imu0/data.csv rows "t[ns], w_x, w_y, w_z [rad/s], a_x, a_y, a_z [m/s^2]"
// (the noise model of imu0/sensor.yaml: odometry/imu_noise_yaml.hpp).

#include <string>
#include <vector>

#include "walkvio/core/types.hpp"

namespace walkvio::io {

struct ImuReadReport {
  std::size_t skipped_non_finite = 0;    ///< rows with NaN/Inf values
  std::size_t skipped_out_of_order = 0;  ///< rows out of stamp order (stamp_order.hpp)
  std::size_t gaps = 0;                  ///< intervals longer than kImuGapFactor median intervals
};

/// An interval between kept samples longer than this many median intervals is warned about.
constexpr double kImuGapFactor = 10.0;

/// Reads the samples. A row with the wrong column count or a non-numeric field is an error naming
/// file and line; rows with non-finite values or stamps out of order are skipped with a warning
/// (the estimator must survive them) and counted in `report`: a row not after the previous one is
/// skipped, a lone row stamped ahead of the rows that follow it (e.g. +1000 s) is dropped
/// (stamp_order.hpp). Gaps in the kept stamps are warned about (file, line after the gap, length).
std::vector<ImuSample> readEurocImu(const std::string& csv_path, ImuReadReport* report = nullptr);

}  // namespace walkvio::io
