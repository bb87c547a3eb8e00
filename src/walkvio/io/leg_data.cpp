#include "walkvio/io/leg_data.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/core/math.hpp"
#include "walkvio/io/sensor_yaml_keys.hpp"
#include "walkvio/io/stamp_order.hpp"
#include "walkvio/io/text_table.hpp"
#include "walkvio/io/yaml_reader.hpp"

namespace walkvio::io {

namespace {

namespace fs = std::filesystem;

constexpr double kTwoPi = 2.0 * kPi;
constexpr std::size_t kHeaderLine = 1;  // readHeaderComment reads the first line

// ---- sensor.yaml -------------------------------------------------------------------------------

int legIndex(const std::string& name) {
  const auto& names = legNames();
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

/// `legs:` either maps project legs to the dataset's names ({LF: {source: FL}} or {LF: FL}) or
/// lists the dataset's names in LF RF LH RH order.
std::array<std::string, kNumLegs> readLegColumns(const YamlNode& node) {
  std::array<std::string, kNumLegs> columns = legNames();
  if (node.isSequence()) {
    const auto names = node.as<std::vector<std::string>>();
    if (names.size() != static_cast<std::size_t>(kNumLegs)) {
      node.fail("expected 4 leg names (LF RF LH RH order)");
    }
    std::copy(names.begin(), names.end(), columns.begin());
    return columns;
  }
  if (!node.isMap()) node.fail("expected a map or a list of 4 names");
  for (const auto& [leg, value] : node.entries()) {
    const int l = legIndex(leg);
    if (l < 0) value.fail("unknown leg (expected LF, RF, LH, RH)");
    if (value.isScalar()) {
      columns[static_cast<std::size_t>(l)] = value.as<std::string>();
    } else if (value.isMap() && value.has("source")) {
      columns[static_cast<std::size_t>(l)] = value.get<std::string>("source");
    } else if (!value.isMap()) {
      value.fail("expected a name or a map with `source`");
    }
  }
  return columns;
}

LegSensorInfo readSensorYaml(const std::string& file) {
  LegSensorInfo info;
  if (!fs::exists(file)) return info;
  const YamlNode root = YamlNode::loadFile(file);
  if (root.isNull()) return info;
  if (!root.isMap()) throw ParseError(file, "expected a YAML map");
  root.read(sensor_yaml::kRobotModel, info.robot_model);
  root.read(sensor_yaml::kJointNames, info.joint_names);
  root.read(sensor_yaml::kRateHz, info.rate_hz);
  root.read(sensor_yaml::kEncoderNoiseRad, info.encoder_noise_rad);
  root.read(sensor_yaml::kFootRadiusM, info.foot_radius_m);
  const YamlNode legs = root.child(sensor_yaml::kLegs);
  if (!legs.absentOrUnknown("LF RF LH RH")) info.leg_columns = readLegColumns(legs);
  return info;
}

// ---- CSV helpers -------------------------------------------------------------------------------

/// Names of the value columns in the '#' header (the timestamp column dropped, units such as
/// " [N]" stripped); empty when the file has no header or the header names no columns.
std::vector<std::string> headerNames(const std::string& file) {
  const std::string header = readHeaderComment(file);
  std::vector<std::string> names;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = header.find(',', start);
    std::string name = header.substr(start, comma == std::string::npos ? comma : comma - start);
    name = name.substr(0, name.find('['));
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.front()))) {
      name.erase(name.begin());
    }
    names.push_back(name);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  names.erase(names.begin());  // the timestamp column
  return names;
}

/// Column (1-based in the row, the stamp is column 1) of each name; throws for a repeated name.
std::map<std::string, std::size_t> columnIndex(const std::vector<std::string>& names,
                                               const std::string& file) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!index.emplace(names[i], i + 2).second) {
      throw ParseError(file, kHeaderLine, "column '" + names[i] + "' appears twice in the header");
    }
  }
  return index;
}

/// Parses every value column of a row (columns 2..); false when one of them is NaN or Inf.
bool parseValues(const TableRow& row, const std::string& file, std::vector<double>& values) {
  values.resize(row.fields.size() - 1);
  for (std::size_t c = 1; c < row.fields.size(); ++c) {
    if (isNonFiniteText(row.fields[c])) return false;
    values[c - 1] = parseDouble(row.fields[c], file, row.line, c + 1);
  }
  return true;
}

/// Applies the skip rules shared by all three files (stamp order: stamp_order.hpp, which looks at
/// `next`, the row after `row` if any) and appends the row to `kept` when it is kept.
template <typename T>
void keepRow(bool finite, const T& sample, const TableRow& row, const TableRow* next,
             const std::string& file, std::vector<T>& kept, std::vector<std::size_t>& kept_lines,
             TableReadCounts& counts) {
  if (!finite) {
    ++counts.skipped_non_finite;
    log::warn("{}:{}: non-finite value, row skipped", file, row.line);
    return;
  }
  counts.skipped_out_of_order +=
      appendInStampOrder(kept, kept_lines, sample, row.line, file,
                         next != nullptr ? peekStamp(next->fields) : std::nullopt);
  counts.rows_read = kept.size();
}

// ---- joint_states.csv --------------------------------------------------------------------------

/// The names of the value columns: from the header, else sensor.yaml, else joint_order; names
/// without a header cover positions only (n columns) or positions then `_vel` (2n columns).
std::vector<std::string> jointColumnNames(const std::string& file,
                                          const std::vector<TableRow>& rows,
                                          const LegSensorInfo& sensor,
                                          const std::vector<std::string>& joint_order) {
  std::vector<std::string> names = headerNames(file);
  if (!names.empty() || rows.empty()) return names;
  const bool from_yaml = !sensor.joint_names.empty();
  const std::vector<std::string>& base = from_yaml ? sensor.joint_names : joint_order;
  const std::size_t values = rows.front().fields.size() - 1;
  if (values != base.size() && values != 2 * base.size()) {
    throw ParseError(file, rows.front().line,
                     "the header names no joints; expected " + std::to_string(base.size()) +
                         " or " + std::to_string(2 * base.size()) + " value columns (" +
                         (from_yaml ? "sensor.yaml joint_names" : "robot joint_order") +
                         "), found " + std::to_string(values));
  }
  names = base;
  if (values == 2 * base.size()) {
    for (const std::string& n : base) names.push_back(n + "_vel");
  }
  return names;
}

/// Value-column numbers (1-based in the row) of each joint's position and, if any, velocity.
struct JointColumns {
  std::vector<std::size_t> position;
  std::vector<std::size_t> velocity;  // empty when the file has no velocities
};

/// Looks up every joint of joint_order in the header index; all or none must have a `_vel` column.
JointColumns jointValueColumns(const std::map<std::string, std::size_t>& index,
                               const std::vector<std::string>& joint_order,
                               const std::string& file) {
  const std::size_t n = joint_order.size();
  JointColumns columns;
  columns.position.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const auto it = index.find(joint_order[j]);
    if (it == index.end()) {
      throw ParseError(file, kHeaderLine,
                       "joint '" + joint_order[j] + "' of the robot config has no column");
    }
    columns.position[j] = it->second;
    const auto vel = index.find(joint_order[j] + "_vel");
    if (vel != index.end()) columns.velocity.push_back(vel->second);
  }
  if (!columns.velocity.empty() && columns.velocity.size() != n) {
    for (const std::string& joint : joint_order) {
      if (index.count(joint + "_vel") == 0) {
        throw ParseError(file, kHeaderLine,
                         "velocity column '" + joint + "_vel' is missing (other joints have one)");
      }
    }
  }
  return columns;
}

/// Throws when a joint position exceeds 2 pi in magnitude (the angles are likely in degrees).
void checkJointPositionRange(const std::vector<double>& values, const TableRow& row,
                             const JointColumns& columns,
                             const std::vector<std::string>& joint_order, const std::string& file) {
  for (std::size_t j = 0; j < joint_order.size(); ++j) {
    const double q = values[columns.position[j] - 2];
    if (std::abs(q) > kTwoPi) {
      throw ParseError(file, row.line,
                       "column " + std::to_string(columns.position[j]) + " (joint '" +
                           joint_order[j] + "') = " + row.fields[columns.position[j] - 1] +
                           ": |position| > 2 pi rad; are the angles in degrees? "
                           "joint_states.csv holds radians");
    }
  }
}

/// Copies the n joint positions (and velocities, when the file has them) of a parsed row into s.
void fillJointState(const std::vector<double>& values, const JointColumns& columns, std::size_t n,
                    JointState& s) {
  s.position_rad.resize(static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < n; ++j) {
    s.position_rad[static_cast<Eigen::Index>(j)] = values[columns.position[j] - 2];
  }
  if (!columns.velocity.empty()) {
    s.velocity_rad_s.resize(static_cast<Eigen::Index>(n));
    for (std::size_t j = 0; j < n; ++j) {
      s.velocity_rad_s[static_cast<Eigen::Index>(j)] = values[columns.velocity[j] - 2];
    }
  }
}

std::vector<JointState> readJointStates(const std::string& file, const LegSensorInfo& sensor,
                                        const std::vector<std::string>& joint_order,
                                        TableReadCounts& counts) {
  std::vector<TableRow> rows = readTable(file, Separator::kComma);
  const std::vector<std::string> names = jointColumnNames(file, rows, sensor, joint_order);
  dropIncompleteLastRow(rows, names.size() + 1, file);
  const std::map<std::string, std::size_t> index = columnIndex(names, file);
  const std::size_t n = joint_order.size();
  const JointColumns columns = jointValueColumns(index, joint_order, file);

  std::vector<JointState> joints;
  joints.reserve(rows.size());
  std::vector<double> values;
  std::vector<std::size_t> kept_lines;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TableRow& row = rows[i];
    const TableRow* next = i + 1 < rows.size() ? &rows[i + 1] : nullptr;
    requireColumns(row, names.size() + 1, file);
    JointState s;
    s.t_ns = parseInt64(row.fields[0], file, row.line, 1);
    const bool finite = parseValues(row, file, values);
    if (finite) {
      checkJointPositionRange(values, row, columns, joint_order, file);
      fillJointState(values, columns, n, s);
    }
    keepRow(finite, s, row, next, file, joints, kept_lines, counts);
  }
  return joints;
}

// ---- legs: contacts.csv and foot_forces.csv ----------------------------------------------------

/// Column of `suffix`-ed leg l among the header names: the dataset's name first, then the project
/// name; 0 when neither is there.
std::size_t legColumn(const std::map<std::string, std::size_t>& index, const LegSensorInfo& sensor,
                      int l, const std::string& suffix) {
  const auto leg = static_cast<std::size_t>(l);
  for (const std::string& name : {sensor.leg_columns[leg], legNames()[leg]}) {
    const auto it = index.find(name + suffix);
    if (it != index.end()) return it->second;
  }
  return 0;
}

std::string legColumnName(const LegSensorInfo& sensor, int l) {
  const auto leg = static_cast<std::size_t>(l);
  const std::string& project = legNames()[leg];
  const std::string& source = sensor.leg_columns[leg];
  return source == project ? project : project + " ('" + source + "')";
}

std::vector<ContactState> readContacts(const std::string& file, const LegSensorInfo& sensor,
                                       TableReadCounts& counts) {
  std::vector<TableRow> rows = readTable(file, Separator::kComma);
  const std::vector<std::string> names = headerNames(file);
  std::array<std::size_t, kNumLegs> column{2, 3, 4, 5};  // header-less: LF RF LH RH
  std::size_t expected = static_cast<std::size_t>(kNumLegs) + 1;
  if (!names.empty()) {
    const auto index = columnIndex(names, file);
    for (int l = 0; l < kNumLegs; ++l) {
      column[static_cast<std::size_t>(l)] = legColumn(index, sensor, l, "");
      if (column[static_cast<std::size_t>(l)] == 0) {
        throw ParseError(file, kHeaderLine,
                         "leg " + legColumnName(sensor, l) + " has no column in the header");
      }
    }
    expected = names.size() + 1;
  }
  dropIncompleteLastRow(rows, expected, file);

  std::vector<ContactState> contacts;
  contacts.reserve(rows.size());
  std::vector<double> values;
  std::vector<std::size_t> kept_lines;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TableRow& row = rows[i];
    const TableRow* next = i + 1 < rows.size() ? &rows[i + 1] : nullptr;
    requireColumns(row, expected, file);
    ContactState s;
    s.t_ns = parseInt64(row.fields[0], file, row.line, 1);
    const bool finite = parseValues(row, file, values);
    if (finite) {
      for (int l = 0; l < kNumLegs; ++l) {
        const std::size_t c = column[static_cast<std::size_t>(l)];
        const double flag = values[c - 2];
        if (flag != 0.0 && flag != 1.0) {
          throw ParseError(file, row.line,
                           "column " + std::to_string(c) + " ('" + row.fields[c - 1] +
                               "'): a contact flag is 0 or 1");
        }
        s.in_contact[static_cast<std::size_t>(l)] = flag == 1.0;
      }
    }
    keepRow(finite, s, row, next, file, contacts, kept_lines, counts);
  }
  return contacts;
}

/// Where each foot's force is: 3 columns (x, y, z) per leg, or one |f| column per leg (in z).
struct ForceLayout {
  bool magnitude_only = false;
  std::array<std::array<std::size_t, 3>, kNumLegs> column{};
  std::size_t expected_columns = 0;
};

std::optional<ForceLayout> vectorLayout(const std::map<std::string, std::size_t>& index,
                                        const LegSensorInfo& sensor) {
  ForceLayout layout;
  for (int l = 0; l < kNumLegs; ++l) {
    for (std::size_t a = 0; a < 3; ++a) {
      const std::string axis(1, "xyz"[a]);
      std::size_t c = legColumn(index, sensor, l, "_f" + axis);
      if (c == 0) c = legColumn(index, sensor, l, "_" + axis);
      if (c == 0) return std::nullopt;
      layout.column[static_cast<std::size_t>(l)][a] = c;
    }
  }
  return layout;
}

std::optional<ForceLayout> magnitudeLayout(const std::map<std::string, std::size_t>& index,
                                           const LegSensorInfo& sensor) {
  ForceLayout layout;
  layout.magnitude_only = true;
  for (int l = 0; l < kNumLegs; ++l) {
    const std::size_t c = legColumn(index, sensor, l, "");
    if (c == 0) return std::nullopt;
    layout.column[static_cast<std::size_t>(l)][2] = c;
  }
  return layout;
}

ForceLayout forceLayout(const std::string& file, const std::vector<TableRow>& rows,
                        const LegSensorInfo& sensor) {
  const std::vector<std::string> names = headerNames(file);
  if (!names.empty()) {
    const auto index = columnIndex(names, file);
    std::optional<ForceLayout> layout = vectorLayout(index, sensor);
    if (!layout) layout = magnitudeLayout(index, sensor);
    if (!layout) {
      throw ParseError(file, kHeaderLine,
                       "the header names neither 3D forces (LF_fx, LF_fy, LF_fz, ... RH_fz) nor "
                       "magnitudes (LF, RF, LH, RH) for every leg");
    }
    layout->expected_columns = names.size() + 1;
    return *layout;
  }
  ForceLayout layout;
  if (rows.empty()) return layout;
  const std::size_t values = rows.front().fields.size() - 1;
  const auto legs = static_cast<std::size_t>(kNumLegs);
  if (values != 3 * legs && values != legs) {
    throw ParseError(file, rows.front().line,
                     "the header names no legs; expected 4 (|f|) or 12 (3D) value columns, found " +
                         std::to_string(values));
  }
  layout.magnitude_only = values == legs;
  for (std::size_t l = 0; l < legs; ++l) {
    for (std::size_t a = 0; a < 3; ++a) {
      layout.column[l][a] = layout.magnitude_only ? (a == 2 ? l + 2 : 0) : 3 * l + a + 2;
    }
  }
  layout.expected_columns = values + 1;
  return layout;
}

std::vector<FootForces> readFootForces(const std::string& file, const LegSensorInfo& sensor,
                                       TableReadCounts& counts) {
  std::vector<TableRow> rows = readTable(file, Separator::kComma);
  const ForceLayout layout = forceLayout(file, rows, sensor);
  dropIncompleteLastRow(rows, layout.expected_columns, file);
  std::vector<FootForces> forces;
  forces.reserve(rows.size());
  std::vector<double> values;
  std::vector<std::size_t> kept_lines;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TableRow& row = rows[i];
    const TableRow* next = i + 1 < rows.size() ? &rows[i + 1] : nullptr;
    requireColumns(row, layout.expected_columns, file);
    FootForces f;
    f.t_ns = parseInt64(row.fields[0], file, row.line, 1);
    f.magnitude_only = layout.magnitude_only;
    const bool finite = parseValues(row, file, values);
    for (std::size_t l = 0; l < static_cast<std::size_t>(kNumLegs) && finite; ++l) {
      Eigen::Vector3d& force = f.force_body_N[l];
      force.setZero();
      for (std::size_t a = 0; a < 3; ++a) {
        const std::size_t c = layout.column[l][a];
        if (c != 0) force[static_cast<Eigen::Index>(a)] = values[c - 2];
      }
    }
    keepRow(finite, f, row, next, file, forces, kept_lines, counts);
  }
  return forces;
}

}  // namespace

LegSensorInfo readLegSensorInfo(const std::string& mav0_dir) {
  return readSensorYaml((fs::path(mav0_dir) / "leg0" / "sensor.yaml").string());
}

std::optional<LegData> readLegData(const std::string& mav0_dir,
                                   const std::vector<std::string>& joint_order,
                                   LegReadReport* report) {
  const fs::path dir = fs::path(mav0_dir) / "leg0";
  if (!fs::is_directory(dir)) return std::nullopt;
  if (joint_order.empty()) throw InvalidArgument("readLegData: empty joint_order");
  LegReadReport local;
  LegReadReport& r = report != nullptr ? *report : local;

  LegData data;
  data.sensor = readSensorYaml((dir / "sensor.yaml").string());
  const fs::path joints = dir / "joint_states.csv";
  if (!fs::exists(joints)) throw ParseError(joints.string(), "missing (leg0 needs joint states)");
  data.joints = readJointStates(joints.string(), data.sensor, joint_order, r.joints);
  if (fs::exists(dir / "contacts.csv")) {
    data.contacts = readContacts((dir / "contacts.csv").string(), data.sensor, r.contacts);
  }
  if (fs::exists(dir / "foot_forces.csv")) {
    data.forces = readFootForces((dir / "foot_forces.csv").string(), data.sensor, r.forces);
  }
  return data;
}

}  // namespace walkvio::io
