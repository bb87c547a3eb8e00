// Leg data readers (mav0/leg0/): joint columns matched by name, velocities, contacts, 4- and
// 12-column foot forces, sensor.yaml, every malformed-input case naming file and line, joint
// interpolation, and the go2_mujoco_sim fixture read end to end with force contact detection.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "../support/fixtures.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/imu_csv.hpp"
#include "walkvio/io/leg_data.hpp"
#include "walkvio/legs/contact_detector.hpp"
#include "walkvio/legs/leg_kinematics.hpp"
#include "walkvio/odometry/robot_config_yaml.hpp"

namespace walkvio::io {
namespace {

namespace fs = std::filesystem;

/// ANYmal joint names, LF RF LH RH x HAA HFE KFE.
std::vector<std::string> jointOrder() {
  std::vector<std::string> names;
  for (const std::string& leg : legNames()) {
    for (const char* j : {"_HAA", "_HFE", "_KFE"}) names.push_back(leg + j);
  }
  return names;
}

/// A fresh <tmp>/<test>/mav0 with an empty leg0 folder.
fs::path makeMav0(const std::string& test) {
  const fs::path mav0 = testing::makeTempDir("leg_data_" + test) / "mav0";
  fs::create_directories(mav0 / "leg0");
  return mav0;
}

std::string write(const fs::path& mav0, const std::string& name, const std::string& text) {
  const fs::path path = mav0 / "leg0" / name;
  std::ofstream(path) << text;
  return path.string();
}

/// Position of joint j (in jointOrder()) in row r, and its velocity: distinct for every cell.
double position(std::size_t r, std::size_t j) {
  return 0.1 * static_cast<double>(j) - 0.5 + 0.01 * static_cast<double>(r);
}
double velocity(std::size_t r, std::size_t j) {
  return -0.2 * static_cast<double>(j) + static_cast<double>(r);
}

/// joint_states.csv with the joints in `columns` order (indices into jointOrder()), 3 rows.
std::string jointCsv(const std::vector<std::size_t>& columns, bool velocities, bool header = true) {
  const auto names = jointOrder();
  std::string s;
  if (header) {
    s = "#timestamp [ns]";
    for (std::size_t c : columns) s += "," + names[c];
    if (velocities) {
      for (std::size_t c : columns) s += "," + names[c] + "_vel";
    }
    s += "\n";
  }
  for (std::size_t r = 0; r < 3; ++r) {
    s += std::to_string(1000 + 10 * r);
    for (std::size_t c : columns) s += "," + std::to_string(position(r, c));
    if (velocities) {
      for (std::size_t c : columns) s += "," + std::to_string(velocity(r, c));
    }
    s += "\n";
  }
  return s;
}

std::vector<std::size_t> identity() {
  std::vector<std::size_t> c(12);
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = i;
  return c;
}

void expectJoints(const LegData& data, bool velocities) {
  ASSERT_EQ(data.joints.size(), 3U);
  for (std::size_t r = 0; r < 3; ++r) {
    const JointState& s = data.joints[r];
    EXPECT_EQ(s.t_ns, static_cast<TimeNs>(1000 + 10 * r));
    ASSERT_EQ(s.position_rad.size(), 12);
    ASSERT_EQ(s.velocity_rad_s.size(), velocities ? 12 : 0);
    for (std::size_t j = 0; j < 12; ++j) {
      const auto i = static_cast<Eigen::Index>(j);
      EXPECT_NEAR(s.position_rad[i], position(r, j), 1e-6) << "row " << r << " joint " << j;
      if (velocities) {
        EXPECT_NEAR(s.velocity_rad_s[i], velocity(r, j), 1e-6);
      }
    }
  }
}

/// Expects a ParseError whose message names "file:line" and contains `fragment`.
void expectParseError(const fs::path& mav0, const std::string& file, std::size_t line,
                      const std::string& fragment) {
  try {
    readLegData(mav0.string(), jointOrder());
    ADD_FAILURE() << "no error for " << file << ":" << line;
  } catch (const ParseError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_NE(what.find(file + ":" + std::to_string(line) + ":"), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(ReadLegData, NoLeg0FolderIsNullopt) {
  const fs::path dir = testing::makeTempDir("leg_data_none") / "mav0";
  fs::create_directories(dir / "imu0");
  EXPECT_FALSE(readLegData(dir.string(), jointOrder()).has_value());
  EXPECT_FALSE(readLegData((dir / "absent").string(), jointOrder()).has_value());
}

TEST(ReadLegData, Leg0WithoutJointStatesIsAnError) {
  const fs::path mav0 = makeMav0("no_joints");
  write(mav0, "contacts.csv", "#timestamp [ns],LF,RF,LH,RH\n1,1,1,1,1\n");
  EXPECT_THROW(readLegData(mav0.string(), jointOrder()), ParseError);
  EXPECT_THROW(readLegData(mav0.string(), {}), InvalidArgument);
}

TEST(ReadLegData, ReordersJointColumnsByHeaderName) {
  const fs::path mav0 = makeMav0("reorder");
  // Positions in a shuffled order, velocities in yet another order.
  const std::vector<std::size_t> shuffled{11, 3, 7, 0, 5, 9, 1, 10, 2, 8, 4, 6};
  const auto names = jointOrder();
  std::string s = "#timestamp [ns]";
  for (std::size_t c : shuffled) s += "," + names[c];
  for (std::size_t i = 12; i-- > 0;) s += "," + names[i] + "_vel";
  s += "\n";
  for (std::size_t r = 0; r < 3; ++r) {
    s += std::to_string(1000 + 10 * r);
    for (std::size_t c : shuffled) s += "," + std::to_string(position(r, c));
    for (std::size_t i = 12; i-- > 0;) s += "," + std::to_string(velocity(r, i));
    s += "\n";
  }
  write(mav0, "joint_states.csv", s);
  LegReadReport report;
  const auto data = readLegData(mav0.string(), jointOrder(), &report);
  ASSERT_TRUE(data.has_value());
  expectJoints(*data, true);
  EXPECT_EQ(report.joints.rows_read, 3U);
  EXPECT_TRUE(data->contacts.empty());
  EXPECT_TRUE(data->forces.empty());
}

TEST(ReadLegData, VelocitiesAbsentGiveEmptyVectors) {
  const fs::path mav0 = makeMav0("no_vel");
  write(mav0, "joint_states.csv", jointCsv({6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5}, false));
  const auto data = readLegData(mav0.string(), jointOrder());
  ASSERT_TRUE(data.has_value());
  expectJoints(*data, false);
}

TEST(ReadLegData, ExtraColumnsAreIgnored) {
  const fs::path mav0 = makeMav0("extra");
  std::string s = "#timestamp [ns],spine_joint";
  for (const std::string& n : jointOrder()) s += "," + n;
  s += "\n";
  for (std::size_t r = 0; r < 3; ++r) {
    s += std::to_string(1000 + 10 * r) + ",2.5";
    for (std::size_t j = 0; j < 12; ++j) s += "," + std::to_string(position(r, j));
    s += "\n";
  }
  write(mav0, "joint_states.csv", s);
  expectJoints(*readLegData(mav0.string(), jointOrder()), false);
}

TEST(ReadLegData, HeaderlessFilesUseSensorYamlNamesOrTheJointOrder) {
  for (bool velocities : {false, true}) {
    const fs::path mav0 = makeMav0(velocities ? "headerless24" : "headerless12");
    write(mav0, "joint_states.csv", jointCsv(identity(), velocities, false));
    expectJoints(*readLegData(mav0.string(), jointOrder()), velocities);
  }
  // sensor.yaml joint_names give the column order of a header-less file.
  const fs::path mav0 = makeMav0("headerless_yaml");
  const std::vector<std::size_t> reversed{11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0};
  write(mav0, "joint_states.csv", jointCsv(reversed, true, false));
  std::string yaml = "joint_names: [";
  for (std::size_t c : reversed) yaml += (c == 11 ? "" : ", ") + jointOrder()[c];
  write(mav0, "sensor.yaml", yaml + "]\n");
  expectJoints(*readLegData(mav0.string(), jointOrder()), true);
}

TEST(ReadLegData, HeaderlessFileWithAnotherColumnCountIsAnError) {
  const fs::path mav0 = makeMav0("headerless13");
  write(mav0, "joint_states.csv", "# no names\n1000,0,0,0,0,0,0,0,0,0,0,0,0,0\n");
  expectParseError(mav0, (mav0 / "leg0" / "joint_states.csv").string(), 2, "expected 12 or 24");
}

TEST(ReadLegData, MissingJointIsNamed) {
  const fs::path mav0 = makeMav0("missing_joint");
  std::vector<std::size_t> columns = identity();
  columns.erase(columns.begin() + 8);  // LH_KFE
  const std::string path = write(mav0, "joint_states.csv", jointCsv(columns, false));
  expectParseError(mav0, path, 1, "'LH_KFE'");
  // A velocity column missing for one joint only.
  const auto names = jointOrder();
  std::string s = "#timestamp [ns]";
  for (const std::string& n : names) s += "," + n;
  for (std::size_t j = 0; j < 11; ++j) s += "," + names[j] + "_vel";
  write(mav0, "joint_states.csv", s + "\n");
  expectParseError(mav0, path, 1, "'RH_KFE_vel'");
}

TEST(ReadLegData, MalformedJointRowsNameFileAndLine) {
  const fs::path mav0 = makeMav0("bad_joints");
  const std::string good = jointCsv(identity(), false);  // header + 3 rows: lines 1..4
  const std::string path = (mav0 / "leg0" / "joint_states.csv").string();
  const std::string next = "1050,0,0,0,0,0,0,0,0,0,0,0,0\n";
  write(mav0, "joint_states.csv", good + "1040,0,0\n" + next);  // short, not last: corrupt
  expectParseError(mav0, path, 5, "expected 13 columns, found 3");
  write(mav0, "joint_states.csv", good + "1040,0,0");  // cut off while recording: dropped
  EXPECT_EQ(readLegData(mav0.string(), jointOrder())->joints.size(), 3U);
  write(mav0, "joint_states.csv", good + "1040,0,0,0,0,0,0,0,0,0,0,0,\n");
  EXPECT_EQ(readLegData(mav0.string(), jointOrder())->joints.size(), 3U);
  write(mav0, "joint_states.csv", good + "1040,0,0,0,abc,0,0,0,0,0,0,0,0\n");
  expectParseError(mav0, path, 5, "column 5 ('abc')");
  write(mav0, "joint_states.csv", good + "1.04e3,0,0,0,0,0,0,0,0,0,0,0,0\n");
  expectParseError(mav0, path, 5, "column 1");
  write(mav0, "joint_states.csv", good + "1040,0,0,0,0,0,0,0,0,0,0,0,\n" + next);
  expectParseError(mav0, path, 5, "column 13 ('')");
}

TEST(ReadLegData, DegreesAreDetected) {
  const fs::path mav0 = makeMav0("degrees");
  const std::string path =
      write(mav0, "joint_states.csv",
            jointCsv(identity(), false) + "1040,0,30.0,-60.0,0,30,-60,0,-30,60,0,-30,60\n");
  expectParseError(mav0, path, 5, "degrees");
  expectParseError(mav0, path, 5, "'LF_HFE'");
  // 2 pi itself is still radians.
  write(mav0, "joint_states.csv",
        jointCsv(identity(), false) + "1040,6.283185,0,0,0,0,0,0,0,0,0,0,-6.283185\n");
  EXPECT_EQ(readLegData(mav0.string(), jointOrder())->joints.size(), 4U);
}

TEST(ReadLegData, NonFiniteRowsAndOutOfOrderStampsAreSkippedAndCounted) {
  const fs::path mav0 = makeMav0("skips");
  write(mav0, "joint_states.csv",
        jointCsv(identity(), false) +
            "1030,nan,0,0,0,0,0,0,0,0,0,0,0\n"   // NaN: skipped
            "1040,0,0,0,0,-inf,0,0,0,0,0,0,0\n"  // Inf: skipped
            "1020,0,0,0,0,0,0,0,0,0,0,0,0\n"     // equal to the last kept stamp: skipped
            "1010,0,0,0,0,0,0,0,0,0,0,0,0\n"     // earlier: skipped
            "1050,0.5,0,0,0,0,0,0,0,0,0,0,0\n");
  write(mav0, "contacts.csv", "#timestamp [ns],LF,RF,LH,RH\n5,1,0,1,0\n5,1,1,1,1\n6,nan,1,1,1\n");
  write(mav0, "foot_forces.csv",
        "#timestamp [ns],LF,RF,LH,RH\n5,1,2,3,4\n4,1,2,3,4\n6,1,NaN,3,4\n");
  LegReadReport report;
  const auto data = readLegData(mav0.string(), jointOrder(), &report);
  ASSERT_TRUE(data.has_value());
  ASSERT_EQ(data->joints.size(), 4U);
  EXPECT_EQ(data->joints.back().t_ns, 1050);
  EXPECT_EQ(data->joints.back().position_rad[0], 0.5);
  EXPECT_EQ(report.joints.rows_read, 4U);
  EXPECT_EQ(report.joints.skipped_non_finite, 2U);
  EXPECT_EQ(report.joints.skipped_out_of_order, 2U);
  EXPECT_EQ(data->contacts.size(), 1U);
  EXPECT_EQ(report.contacts.skipped_out_of_order, 1U);
  EXPECT_EQ(report.contacts.skipped_non_finite, 1U);
  EXPECT_EQ(data->forces.size(), 1U);
  EXPECT_EQ(report.forces.skipped_out_of_order, 1U);
  EXPECT_EQ(report.forces.skipped_non_finite, 1U);
}

TEST(ReadLegData, ALoneStampJumpingAheadIsDroppedNotTheRowsAfterIt) {
  // One joint row 1000 s ahead (a clock glitch): before stamp_order.hpp every later row was
  // skipped; now that one row goes. A contact row 1000 s behind is skipped as before.
  const fs::path mav0 = makeMav0("jump");
  write(mav0, "joint_states.csv",
        jointCsv(identity(), false) +
            "1000000001030,0,0,0,0,0,0,0,0,0,0,0,0\n"
            "1040,0,0,0,0,0,0,0,0,0,0,0,0\n1050,0,0,0,0,0,0,0,0,0,0,0,0\n");
  write(mav0, "contacts.csv",
        "#timestamp [ns],LF,RF,LH,RH\n5,1,0,1,0\n6,1,1,1,1\n-999999999993,1,1,1,1\n8,0,0,0,0\n");
  LegReadReport report;
  const auto data = readLegData(mav0.string(), jointOrder(), &report);
  ASSERT_TRUE(data.has_value());
  ASSERT_EQ(data->joints.size(), 5U);
  EXPECT_EQ(data->joints[3].t_ns, 1040);
  EXPECT_EQ(data->joints.back().t_ns, 1050);
  EXPECT_EQ(report.joints.skipped_out_of_order, 1U);
  EXPECT_EQ(report.joints.rows_read, 5U);
  ASSERT_EQ(data->contacts.size(), 3U);
  EXPECT_EQ(data->contacts.back().t_ns, 8);
  EXPECT_EQ(report.contacts.skipped_out_of_order, 1U);
}

const char* kJointsOk =
    "1000,0,0,0,0,0,0,0,0,0,0,0,0\n"
    "2000,0,0,0,0,0,0,0,0,0,0,0,0\n";

TEST(ReadLegData, ContactsAreMatchedByLegName) {
  const fs::path mav0 = makeMav0("contacts");
  write(mav0, "joint_states.csv", kJointsOk);
  write(mav0, "contacts.csv", "#timestamp [ns],RH,LH,RF,LF\n10,1,0,0,0\n20,0,1,1,0\n");
  const auto data = readLegData(mav0.string(), jointOrder());
  ASSERT_EQ(data->contacts.size(), 2U);
  EXPECT_EQ(data->contacts[0].t_ns, 10);
  EXPECT_EQ(data->contacts[0].in_contact, (std::array<bool, 4>{false, false, false, true}));
  EXPECT_EQ(data->contacts[1].in_contact, (std::array<bool, 4>{false, true, true, false}));
  // Header-less: LF RF LH RH.
  write(mav0, "contacts.csv", "10,1,0,0,1\n");
  EXPECT_EQ(readLegData(mav0.string(), jointOrder())->contacts[0].in_contact,
            (std::array<bool, 4>{true, false, false, true}));
}

TEST(ReadLegData, MalformedContactsNameFileAndLine) {
  const fs::path mav0 = makeMav0("bad_contacts");
  write(mav0, "joint_states.csv", kJointsOk);
  const std::string head = "#timestamp [ns],LF,RF,LH,RH\n10,1,1,1,1\n";
  const std::string path = write(mav0, "contacts.csv", head + "20,1,2,1,1\n");
  expectParseError(mav0, path, 3, "column 3 ('2'): a contact flag is 0 or 1");
  write(mav0, "contacts.csv", head + "20,1,1,1\n30,1,1,1,1\n");
  expectParseError(mav0, path, 3, "expected 5 columns, found 4");
  write(mav0, "contacts.csv", head + "20,1,1");  // a cut-off last row is dropped
  EXPECT_EQ(readLegData(mav0.string(), jointOrder())->contacts.size(), 1U);
  write(mav0, "contacts.csv", head + "20,1,yes,1,1\n");
  expectParseError(mav0, path, 3, "column 3 ('yes')");
  write(mav0, "contacts.csv", "#timestamp [ns],LF,RF,LH,XX\n10,1,1,1,1\n");
  expectParseError(mav0, path, 1, "leg RH");
}

TEST(ReadLegData, ForcesWith12ColumnsAre3dVectors) {
  const fs::path mav0 = makeMav0("forces12");
  write(mav0, "joint_states.csv", kJointsOk);
  // The legs in another order: RH, LH, RF, LF.
  std::string s = "#timestamp [ns]";
  for (const char* leg : {"RH", "LH", "RF", "LF"}) {
    for (const char* a : {"fx", "fy", "fz"}) s += std::string(",") + leg + "_" + a + " [N]";
  }
  s += "\n10,1,2,3,4,5,6,7,8,9,10,11,12\n";
  write(mav0, "foot_forces.csv", s);
  const auto data = readLegData(mav0.string(), jointOrder());
  ASSERT_EQ(data->forces.size(), 1U);
  const FootForces& f = data->forces[0];
  EXPECT_EQ(f.t_ns, 10);
  EXPECT_FALSE(f.magnitude_only);
  EXPECT_EQ(f.force_body_N[0], Eigen::Vector3d(10, 11, 12));  // LF
  EXPECT_EQ(f.force_body_N[1], Eigen::Vector3d(7, 8, 9));     // RF
  EXPECT_EQ(f.force_body_N[2], Eigen::Vector3d(4, 5, 6));     // LH
  EXPECT_EQ(f.force_body_N[3], Eigen::Vector3d(1, 2, 3));     // RH
  // Header-less 12 columns: LF RF LH RH x (x, y, z).
  write(mav0, "foot_forces.csv", "10,1,2,3,4,5,6,7,8,9,10,11,12\n");
  const auto plain = readLegData(mav0.string(), jointOrder());
  EXPECT_EQ(plain->forces[0].force_body_N[1], Eigen::Vector3d(4, 5, 6));
  EXPECT_FALSE(plain->forces[0].magnitude_only);
}

TEST(ReadLegData, ForcesWith4ColumnsAreMagnitudesUnderTheSensorYamlLegNames) {
  const fs::path mav0 = makeMav0("forces4");
  write(mav0, "joint_states.csv", kJointsOk);
  write(mav0, "sensor.yaml",
        "robot_model: go2.urdf   # comment\n"
        "rate_hz: 500\n"
        "encoder_noise_rad: 0.0\n"
        "foot_radius_m: 0.022\n"
        "legs:\n"
        "  LF: {source: FL, joints: [a, b, c], foot_link: FL_foot}\n"
        "  RF: {source: FR}\n"
        "  LH: {source: RL}\n"
        "  RH: {source: RR}\n"
        "contacts: none\n");
  write(mav0, "foot_forces.csv", "#timestamp [ns],RR,RL,FR,FL\n10,1.5,2.5,3.5,4.5\n");
  const auto data = readLegData(mav0.string(), jointOrder());
  ASSERT_EQ(data->forces.size(), 1U);
  const FootForces& f = data->forces[0];
  EXPECT_TRUE(f.magnitude_only);
  EXPECT_EQ(f.force_body_N[0], Eigen::Vector3d(0, 0, 4.5));  // LF = FL
  EXPECT_EQ(f.force_body_N[1], Eigen::Vector3d(0, 0, 3.5));  // RF = FR
  EXPECT_EQ(f.force_body_N[2], Eigen::Vector3d(0, 0, 2.5));  // LH = RL
  EXPECT_EQ(f.force_body_N[3], Eigen::Vector3d(0, 0, 1.5));  // RH = RR
  EXPECT_EQ(data->sensor.robot_model, "go2.urdf");
  EXPECT_EQ(data->sensor.rate_hz, 500.0);
  ASSERT_TRUE(data->sensor.encoder_noise_rad.has_value());
  EXPECT_EQ(*data->sensor.encoder_noise_rad, 0.0);
  ASSERT_TRUE(data->sensor.foot_radius_m.has_value());
  EXPECT_EQ(*data->sensor.foot_radius_m, 0.022);
  EXPECT_EQ(data->sensor.leg_columns, (std::array<std::string, 4>{"FL", "FR", "RL", "RR"}));
  // Header-less 4 columns: LF RF LH RH.
  write(mav0, "foot_forces.csv", "10,1,2,3,4\n");
  const auto plain = readLegData(mav0.string(), jointOrder());
  EXPECT_TRUE(plain->forces[0].magnitude_only);
  EXPECT_EQ(plain->forces[0].force_body_N[3], Eigen::Vector3d(0, 0, 4));
}

TEST(ReadLegData, MalformedForcesNameFileAndLine) {
  const fs::path mav0 = makeMav0("bad_forces");
  write(mav0, "joint_states.csv", kJointsOk);
  const std::string path =
      write(mav0, "foot_forces.csv", "#timestamp [ns],LF,RF,LH,RH\n10,1,2,3\n20,1,2,3,4\n");
  expectParseError(mav0, path, 2, "expected 5 columns, found 4");
  write(mav0, "foot_forces.csv", "#timestamp [ns],LF,RF,LH,RH\n10,1,2,3,4\n20,1,2,3");
  EXPECT_EQ(readLegData(mav0.string(), jointOrder())->forces.size(), 1U);
  write(mav0, "foot_forces.csv", "#timestamp [ns],LF,RF,LH,RH\n10,1,2,3,4\n20,1,2,x3,4\n");
  expectParseError(mav0, path, 3, "column 4 ('x3')");
  write(mav0, "foot_forces.csv", "#timestamp [ns],LF_fx,LF_fy,LF_fz,RF\n10,1,2,3,4\n");
  expectParseError(mav0, path, 1, "neither 3D forces");
  write(mav0, "foot_forces.csv", "# forces\n10,1,2,3,4,5,6\n");
  expectParseError(mav0, path, 2, "expected 4 (|f|) or 12 (3D) value columns, found 6");
}

TEST(ReadLegData, SensorYamlKeysAreOptionalAndTyped) {
  const fs::path mav0 = makeMav0("yaml");
  write(mav0, "joint_states.csv", kJointsOk);
  const auto defaults = readLegData(mav0.string(), jointOrder());
  EXPECT_TRUE(defaults->sensor.robot_model.empty());
  EXPECT_EQ(defaults->sensor.rate_hz, 0.0);
  EXPECT_FALSE(defaults->sensor.encoder_noise_rad.has_value());
  EXPECT_EQ(defaults->sensor.leg_columns, legNames());
  EXPECT_TRUE(readLegSensorInfo((mav0 / "absent").string()).joint_names.empty());
  // The generator's list form; readLegSensorInfo reads sensor.yaml alone.
  write(mav0, "sensor.yaml", "legs: [LF, RF, LH, RH]\nrate_hz: 400\nrobot_model: anymal_c\n");
  EXPECT_EQ(readLegData(mav0.string(), jointOrder())->sensor.leg_columns, legNames());
  EXPECT_EQ(readLegSensorInfo(mav0.string()).robot_model, "anymal_c");
  EXPECT_EQ(readLegSensorInfo(mav0.string()).rate_hz, 400.0);
  write(mav0, "sensor.yaml", "rate_hz: fast\n");
  try {
    readLegData(mav0.string(), jointOrder());
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "rate_hz");
    EXPECT_NE(std::string(e.what()).find("sensor.yaml"), std::string::npos) << e.what();
  }
  write(mav0, "sensor.yaml", "legs: {XX: {source: FL}}\n");
  EXPECT_THROW(readLegData(mav0.string(), jointOrder()), ConfigError);
  write(mav0, "sensor.yaml", "legs: [FL, FR]\n");
  EXPECT_THROW(readLegData(mav0.string(), jointOrder()), ConfigError);
  write(mav0, "sensor.yaml", "rate_hz: [1,\n");
  EXPECT_THROW(readLegData(mav0.string(), jointOrder()), ParseError);
}

// ---- the go2_mujoco_sim fixture ---------------------------------------------------------------

TEST(ReadLegDataGo2Fixture, ReadsJointsForcesAndDetectsContacts) {
  const fs::path mav0 = testing::fixturesDir() / "go2_mujoco_sim" / "mav0";
  WALKVIO_REQUIRE_FIXTURE(mav0);
  const legs::RobotConfig robot =
      odometry::loadRobotConfig((fs::path(WALKVIO_SOURCE_DIR) / "config" / "robots" / "go2.yaml").string());
  LegReadReport report;
  const auto data = readLegData(mav0.string(), robot.joint_order, &report);
  ASSERT_TRUE(data.has_value());
  ASSERT_EQ(data->joints.size(), 4090U);
  EXPECT_EQ(report.joints.skipped_non_finite + report.joints.skipped_out_of_order, 0U);
  EXPECT_EQ(data->joints.front().t_ns, 2'000'000);
  EXPECT_EQ(data->joints.back().t_ns, 4090 * TimeNs{2'000'000});
  EXPECT_EQ(data->joints.front().velocity_rad_s.size(), 12);
  // Row 1 of the file: FL_thigh 0.900136828, RR_calf -1.80035067 (the "home" pose).
  EXPECT_NEAR(data->joints.front().position_rad[1], 0.900136828, 1e-12);
  EXPECT_NEAR(data->joints.front().position_rad[11], -1.80035067, 1e-12);
  EXPECT_EQ(data->sensor.joint_names, robot.joint_order);
  EXPECT_EQ(data->sensor.rate_hz, 500.0);
  EXPECT_EQ(data->sensor.leg_columns, (std::array<std::string, 4>{"FL", "FR", "RL", "RR"}));
  EXPECT_TRUE(data->contacts.empty());
  ASSERT_EQ(data->forces.size(), 4090U);
  EXPECT_TRUE(std::all_of(data->forces.begin(), data->forces.end(),
                          [](const FootForces& f) { return f.magnitude_only; }));

  // Per-leg contact fractions of the fixture's README (|f| > 0) against force hysteresis with the
  // default thresholds (12 / 6 N): the hysteresis drops the brief light touches, within 0.05.
  legs::ContactOptions options;
  options.source = legs::ContactSource::kForce;
  const std::array<double, 4> readme{0.683, 0.702, 0.711, 0.681};
  for (legs::ContactSource source :
       {legs::ContactSource::kForce, legs::ContactSource::kProbability}) {
    options.source = source;
    const auto contacts = legs::detectContacts(data->forces, options);
    ASSERT_EQ(contacts.size(), data->forces.size());
    for (std::size_t l = 0; l < 4; ++l) {
      const auto n = std::count_if(contacts.begin(), contacts.end(),
                                   [&](const ContactState& c) { return c.in_contact[l]; });
      const double fraction = static_cast<double>(n) / static_cast<double>(contacts.size());
      EXPECT_NEAR(fraction, readme[l], 0.05) << legs::toString(source) << " leg " << legNames()[l];
    }
  }
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

TEST(ReadLegDataGo2Fixture, KinematicTermAgreesWithTheStanceFeet) {
  const fs::path mav0 = testing::fixturesDir() / "go2_mujoco_sim" / "mav0";
  WALKVIO_REQUIRE_FIXTURE(mav0);
  legs::RobotConfig robot =
      odometry::loadRobotConfig((fs::path(WALKVIO_SOURCE_DIR) / "config" / "robots" / "go2.yaml").string());
  WALKVIO_REQUIRE_FIXTURE(robot.urdf_path);
  robot.T_body_base = Se3::identity();  // the fixture's IMU signals are those of the base origin
  const legs::LegKinematics kinematics(robot);
  const auto data = readLegData(mav0.string(), robot.joint_order);
  const auto imu = readEurocImu((mav0 / "imu0" / "data.csv").string());
  ASSERT_EQ(imu.size(), data->joints.size());

  legs::ContactOptions options;
  options.source = legs::ContactSource::kProbability;
  legs::ContactDetector detector(options);
  legs::ContactOptions force_options;
  force_options.source = legs::ContactSource::kForce;
  const auto by_force = legs::detectContacts(data->forces, force_options);
  const std::array<double, 4> readme{0.683, 0.702, 0.711, 0.681};
  std::array<std::vector<double>, 4> k_stance;  // the kinematic log-odds with |f| > 40 N
  std::array<std::vector<double>, 4> k_swing;   // ... with |f| = 0
  std::array<int, 4> agree{};
  std::array<int, 4> in_contact{};
  for (std::size_t i = 0; i < data->joints.size(); ++i) {
    const JointState& q = data->joints[i];
    ASSERT_EQ(imu[i].t_ns, q.t_ns);
    legs::FootKinematics k;
    k.omega_body = imu[i].gyro_rad_s;
    for (int l = 0; l < kNumLegs; ++l) {
      const auto leg = static_cast<std::size_t>(l);
      const std::array<int, 3> idx = kinematics.legJointIndices(l);
      const Eigen::Vector3d qdot(q.velocity_rad_s[idx[0]], q.velocity_rad_s[idx[1]],
                                 q.velocity_rad_s[idx[2]]);
      k.p_body_foot[leg] = kinematics.footPositionBody(l, q.position_rad);
      k.v_body_foot[leg] = kinematics.footJacobianBody(l, q.position_rad) * qdot;
    }
    const ContactState c = detector.updateWithKinematics(data->forces[i], k);
    for (std::size_t l = 0; l < 4; ++l) {
      const double p = detector.probability()[l];
      const double f = data->forces[i].force_body_N[l].norm();
      const double k_term =
          std::log(p / (1.0 - p)) - (f - options.force_mid_N) / options.force_scale_N;
      if (q.t_ns > 500'000'000) {  // after the landing
        if (f > 40.0) k_stance[l].push_back(k_term);
        if (f == 0.0) k_swing[l].push_back(k_term);
      }
      agree[l] += c.in_contact[l] == by_force[i].in_contact[l];
      in_contact[l] += c.in_contact[l];
    }
  }
  const double n = static_cast<double>(data->joints.size());
  for (std::size_t l = 0; l < 4; ++l) {
    // Stance feet creep ~20 mm/s (README), well inside kinematic_sigma_m_s: k near +w; swinging
    // feet move at several 0.1 m/s relative to the stance feet: k near -w. Measured medians:
    // +1.93..+1.95 and -2.0 for w = 2.
    EXPECT_GT(median(k_stance[l]), 0.8 * options.kinematic_weight) << legNames()[l];
    EXPECT_LT(median(k_swing[l]), -0.8 * options.kinematic_weight) << legNames()[l];
    EXPECT_GT(agree[l] / n, 0.97) << legNames()[l];  // measured 0.988..0.993
    EXPECT_NEAR(in_contact[l] / n, readme[l], 0.05) << legNames()[l];
  }
}

}  // namespace
}  // namespace walkvio::io
