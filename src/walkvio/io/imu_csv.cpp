#include "walkvio/io/imu_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"
#include "walkvio/io/stamp_order.hpp"
#include "walkvio/io/text_table.hpp"
#include "walkvio/io/yaml_reader.hpp"

namespace walkvio::io {

namespace {

/// Warns about every interval longer than kImuGapFactor times the median one; returns the count.
std::size_t warnAboutGaps(const std::vector<ImuSample>& samples,
                          const std::vector<std::size_t>& lines, const std::string& path) {
  if (samples.size() < 3) return 0;
  std::vector<std::uint64_t> dt_ns(samples.size() - 1);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    // Stamps increase strictly, so the difference is positive and fits in 64 unsigned bits.
    dt_ns[i - 1] = static_cast<std::uint64_t>(samples[i].t_ns) -
                   static_cast<std::uint64_t>(samples[i - 1].t_ns);
  }
  std::vector<std::uint64_t> sorted = dt_ns;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double median_ns = static_cast<double>(sorted[sorted.size() / 2]);
  std::size_t gaps = 0;
  for (std::size_t i = 0; i < dt_ns.size(); ++i) {
    const double dt = static_cast<double>(dt_ns[i]);
    if (dt <= kImuGapFactor * median_ns) continue;
    ++gaps;
    log::warn("{}:{}: gap of {:.3f} s in the IMU stamps ({:.0f} median intervals)", path,
              lines[i + 1], dt * 1e-9, dt / median_ns);
  }
  return gaps;
}

}  // namespace

std::vector<ImuSample> readEurocImu(const std::string& path, ImuReadReport* report) {
  ImuReadReport local;
  ImuReadReport& r = report != nullptr ? *report : local;
  std::vector<ImuSample> samples;
  std::vector<std::size_t> lines;
  std::vector<TableRow> rows = readTable(path, Separator::kComma);
  dropIncompleteLastRow(rows, 7, path);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TableRow& row = rows[i];
    requireColumns(row, 7, path);
    ImuSample s;
    s.t_ns = parseInt64(row.fields[0], path, row.line, 1);
    double v[6];
    bool finite = true;
    for (int c = 0; c < 6 && finite; ++c) {
      const std::string& f = row.fields[static_cast<std::size_t>(c + 1)];
      finite = !isNonFiniteText(f);
      if (finite) v[c] = parseDouble(f, path, row.line, static_cast<std::size_t>(c + 2));
    }
    if (!finite) {
      ++r.skipped_non_finite;
      log::warn("{}:{}: non-finite IMU sample skipped", path, row.line);
      continue;
    }
    s.gyro_rad_s = Eigen::Vector3d(v[0], v[1], v[2]);
    s.accel_m_s2 = Eigen::Vector3d(v[3], v[4], v[5]);
    r.skipped_out_of_order += appendInStampOrder(
        samples, lines, s, row.line, path,
        i + 1 < rows.size() ? peekStamp(rows[i + 1].fields) : std::nullopt);
  }
  r.gaps = warnAboutGaps(samples, lines, path);
  return samples;
}

}  // namespace walkvio::io
