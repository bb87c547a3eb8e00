// imu0/data.csv reading under faults (docs/robustness.md): every spelling of NaN/Inf is skipped,
// not an error; duplicate, swapped and backward stamps are skipped; a lone stamp jumping ahead
// (+1000 s) is dropped instead of every row after it; gaps are counted; a number out of double
// range or with letters is an error naming file, line and column.

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "../support/fixtures.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/imu_csv.hpp"

namespace walkvio::io {
namespace {

namespace fs = std::filesystem;

std::string writeCsv(const std::string& test, const std::string& rows) {
  const fs::path path = testing::makeTempDir("imu_csv_" + test) / "data.csv";
  std::ofstream(path) << "#timestamp [ns],w_x,w_y,w_z,a_x,a_y,a_z\n" << rows;
  return path.string();
}

/// Rows at 1000, 1010, ... ns (5 ms apart in spirit; only the spacing matters) with gyro x = i.
std::string rows(int first, int count) {
  std::string s;
  for (int i = first; i < first + count; ++i) {
    s += std::to_string(1000 + 10 * i) + "," + std::to_string(i) + ",0,0,0,0,9.81\n";
  }
  return s;
}

std::vector<TimeNs> stamps(const std::vector<ImuSample>& samples) {
  std::vector<TimeNs> t;
  for (const ImuSample& s : samples) t.push_back(s.t_ns);
  return t;
}

TEST(ReadEurocImu, EverySpellingOfNanAndInfIsSkipped) {
  const std::string path = writeCsv(
      "nonfinite", rows(0, 2) + "1020,nan,0,0,0,0,9.81\n1030,0,-Inf,0,0,0,9.81\n"
                   "1040,0,0,+INF,0,0,9.81\n1050,0,0,0,-nan,0,9.81\n1060,0,0,0,0,infinity,9.81\n"
                   "1070,0,0,0,0,0,NaN(0x1)\n" + rows(8, 2));
  ImuReadReport report;
  const auto samples = readEurocImu(path, &report);
  EXPECT_EQ(samples.size(), 4U);
  EXPECT_EQ(report.skipped_non_finite, 6U);
  EXPECT_EQ(report.skipped_out_of_order, 0U);
}

TEST(ReadEurocImu, OutOfOrderStampsAreSkipped) {
  // duplicate of 1020, then 1025 (before the kept 1030: the 1030 row is the one dropped), then a
  // stamp 1000 s in the past.
  const std::string path = writeCsv(
      "order", rows(0, 3) + "1020,9,0,0,0,0,9.81\n1030,3,0,0,0,0,9.81\n1025,7,0,0,0,0,9.81\n"
               "-999999998960,8,0,0,0,0,9.81\n" + rows(4, 2));
  ImuReadReport report;
  const auto samples = readEurocImu(path, &report);
  EXPECT_EQ(stamps(samples), (std::vector<TimeNs>{1000, 1010, 1020, 1025, 1040, 1050}));
  EXPECT_EQ(samples[2].gyro_rad_s.x(), 2.0);  // the first of the duplicates is kept
  EXPECT_EQ(report.skipped_out_of_order, 3U);
}

TEST(ReadEurocImu, ALoneJumpAheadIsDroppedNotTheRowsAfterIt) {
  const std::string path =
      writeCsv("jump", rows(0, 5) + "1000000001050,5,0,0,0,0,9.81\n" + rows(6, 20));
  ImuReadReport report;
  const auto samples = readEurocImu(path, &report);
  ASSERT_EQ(samples.size(), 25U);
  EXPECT_EQ(samples.back().t_ns, 1250);
  EXPECT_EQ(report.skipped_out_of_order, 1U);
  EXPECT_EQ(report.gaps, 0U);
}

TEST(ReadEurocImu, AGlitchAtTheStartIsToldApartByTheNextRow) {
  // +1000 s on the first row: the rows after it continue without it, so it is the one dropped.
  ImuReadReport ahead;
  const auto first = readEurocImu(writeCsv("first_ahead", "1000000001000,0,0,0,0,0,9.81\n" +
                                                              rows(1, 9)), &ahead);
  EXPECT_EQ(stamps(first).front(), 1010);
  EXPECT_EQ(first.size(), 9U);
  EXPECT_EQ(ahead.skipped_out_of_order, 1U);
  // -1000 s on the second row: the third row continues after the first, so the second goes.
  ImuReadReport behind;
  const auto second = readEurocImu(
      writeCsv("second_behind", rows(0, 1) + "-999999998990,1,0,0,0,0,9.81\n" + rows(2, 8)),
      &behind);
  EXPECT_EQ(stamps(second).front(), 1000);
  EXPECT_EQ(second.size(), 9U);
  EXPECT_EQ(behind.skipped_out_of_order, 1U);
  EXPECT_EQ(behind.gaps, 0U);
}

TEST(ReadEurocImu, AJumpOfTheWholeRestIsAGapNotDroppedData) {
  std::string text = rows(0, 10);
  for (int i = 0; i < 10; ++i) {
    text += std::to_string(1000000000000 + 10 * i) + ",0,0,0,0,0,9.81\n";
  }
  ImuReadReport report;
  const auto samples = readEurocImu(writeCsv("clock_jump", text), &report);
  EXPECT_EQ(samples.size(), 20U);
  EXPECT_EQ(report.skipped_out_of_order, 0U);
  EXPECT_EQ(report.gaps, 1U);
}

TEST(ReadEurocImu, GapsLongerThanTenMedianIntervalsAreCounted) {
  ImuReadReport report;
  readEurocImu(writeCsv("gaps", rows(0, 10) + rows(19, 10) + rows(40, 10)), &report);
  EXPECT_EQ(report.gaps, 1U);  // 100 ns (10 intervals) is not a gap, 120 ns is
}

TEST(ReadEurocImu, MalformedNumbersNameFileLineAndColumn) {
  const auto expect = [](const std::string& test, const std::string& row, const std::string& what) {
    const std::string path = writeCsv(test, rows(0, 2) + row);
    try {
      readEurocImu(path);
      ADD_FAILURE() << row << " accepted";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), 4U);
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect("letters", "1020,0.0x1,0,0,0,0,9.81\n", "column 2 ('0.0x1') is not a number");
  expect("range", "1020,0,1e999,0,0,0,9.81\n", "column 3 ('1e999') is out of range");
  // A short row followed by another is a corrupt file (a short LAST row is a cut-off recording).
  expect("truncated", "1020,0,0\n1030,0,0,0,0,0,9.81\n", "expected 7 columns, found 3");
}

TEST(ReadEurocImu, ACutOffLastRowIsDropped) {
  EXPECT_EQ(readEurocImu(writeCsv("cut", rows(0, 3) + "1030,0,0")).size(), 3U);
  EXPECT_EQ(readEurocImu(writeCsv("cut_comma", rows(0, 3) + "1030,0,0,0,0,0,\n")).size(), 3U);
  EXPECT_EQ(readEurocImu(writeCsv("cut_stamp", rows(0, 3) + "10")).size(), 3U);
}

}  // namespace
}  // namespace walkvio::io
