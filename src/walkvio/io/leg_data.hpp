#pragma once
// Leg sensor data of a dataset: the files of <seq>/mav0/leg0/.
//
//   joint_states.csv  #timestamp [ns],<joint names>[,<name>_vel ...]  [rad], [rad/s]
//   contacts.csv      #timestamp [ns],LF,RF,LH,RH                      flags 0/1
//   foot_forces.csv   #timestamp [ns],LF_fx [N],LF_fy [N],LF_fz [N],...  3D, body frame [N]
//                  or #timestamp [ns],LF,RF,LH,RH                      |f| per foot [N]
//   sensor.yaml       robot_model, joint_names, rate_hz, encoder_noise_rad, foot_radius_m, legs
//
// Joint columns are matched by name against the robot config's joint order, so a file may list the
// joints in any order; the returned vectors are always in the requested order. Leg columns are
// matched by the project names LF, RF, LH, RH or by the dataset's own names given in sensor.yaml
// (`legs: {LF: {source: FL}, ...}`, or a list `legs: [FL, FR, RL, RR]` in LF RF LH RH order).
// Format details and defaults: docs/legs.md, "Leg data and contact detection".

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "walkvio/core/time.hpp"
#include "walkvio/core/types.hpp"

namespace walkvio::io {

/// The contents of leg0/sensor.yaml (every key optional in the file).
struct LegSensorInfo {
  std::string robot_model;               ///< e.g. "anymal_c" or "go2.urdf"
  std::vector<std::string> joint_names;  ///< order of the joint_states.csv columns
  double rate_hz = 0.0;                  ///< 0 when not given
  std::optional<double> encoder_noise_rad;
  std::optional<double> foot_radius_m;
  std::array<std::string, kNumLegs> leg_columns = legNames();  ///< dataset names of LF RF LH RH
};

struct LegData {
  LegSensorInfo sensor;
  std::vector<JointState> joints;      ///< in the requested joint order; velocities if the file has
                                       ///< <name>_vel columns, else empty velocity vectors
  std::vector<ContactState> contacts;  ///< empty when there is no contacts.csv
  std::vector<FootForces> forces;      ///< empty when there is no foot_forces.csv
};

/// Rows of one file that were dropped (each with a log::warn).
struct TableReadCounts {
  std::size_t rows_read = 0;             ///< rows kept
  std::size_t skipped_non_finite = 0;    ///< rows with a NaN or Inf value
  std::size_t skipped_out_of_order = 0;  ///< rows out of stamp order (stamp_order.hpp: a row not
                                         ///< after the previous one, or a lone jump ahead)
};

struct LegReadReport {
  TableReadCounts joints;
  TableReadCounts contacts;
  TableReadCounts forces;
};

/// Only <mav0_dir>/leg0/sensor.yaml (defaults when absent), e.g. to find the robot config and so
/// the joint order before reading the data. Throws as readLegData for a malformed file.
LegSensorInfo readLegSensorInfo(const std::string& mav0_dir);

/// Reads <mav0_dir>/leg0/. Returns nullopt when there is no leg0 folder; a leg0 folder without
/// joint_states.csv is an error.
///
/// joint_order: the robot config's joint names. The header's names are matched by name (any column
/// order). A file whose header carries no names takes its names from sensor.yaml `joint_names`, or,
/// failing that, is read in joint_order if it has n or 2n value columns (n = joint_order.size()).
/// Velocities are read when every joint has a `<name>_vel` column.
///
/// Throws ParseError naming the file (and the line where there is one) for: a joint of joint_order
/// missing from the file, a row with the wrong column count or a non-numeric field, a contact flag
/// other than 0/1, |joint position| > 2 pi (the message suggests degrees), an unknown foot_forces
/// layout; ParseError/ConfigError naming sensor.yaml and the key for a malformed sensor.yaml;
/// InvalidArgument for an empty joint_order. Rows with NaN/Inf values and rows whose stamp is not
/// after the previous row are skipped with a warning and counted in `report`; a lone row stamped
/// ahead of the rows that follow it (e.g. +1000 s) is dropped instead (stamp_order.hpp).
std::optional<LegData> readLegData(const std::string& mav0_dir,
                                   const std::vector<std::string>& joint_order,
                                   LegReadReport* report = nullptr);

}  // namespace walkvio::io
