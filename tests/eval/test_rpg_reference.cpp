// The evaluator must reproduce the rpg trajectory evaluation tool's own figures on real data:
// 20 EuRoC MH_04 estimates (../shared/fixtures/rpg_euroc_mh04/reference_summary.csv), to 1e-6
// relative.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "../support/fixtures.hpp"
#include "walkvio/eval/evaluate.hpp"
#include "walkvio/io/text_table.hpp"
#include "walkvio/io/trajectory_io.hpp"

namespace walkvio {
namespace {

namespace fs = std::filesystem;

const fs::path kFixture = testing::fixturesDir() / "rpg_euroc_mh04";

struct ReferenceRow {
  std::map<std::string, std::string> fields;
  double number(const std::string& key) const { return std::stod(fields.at(key)); }
};

std::vector<ReferenceRow> readReference() {
  const std::string path = (kFixture / "reference_summary.csv").string();
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (f == nullptr) return {};
  std::fclose(f);
  const auto rows = io::readTable(path, io::Separator::kComma);  // header is row 0 (no '#')
  std::vector<ReferenceRow> out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ReferenceRow row;
    for (std::size_t c = 0; c < rows[0].fields.size(); ++c) {
      row.fields[rows[0].fields[c]] = rows[r].fields.at(c);
    }
    out.push_back(row);
  }
  return out;
}

fs::path estimateFolder(const ReferenceRow& row) {
  return kFixture / ("laptop_" + row.fields.at("alg") + "_" + row.fields.at("dataset"));
}

fs::path estimateFile(const ReferenceRow& row) {
  return estimateFolder(row) / fs::path(row.fields.at("est_file")).filename();
}

void expectRelNear(double actual, double expected, const std::string& what) {
  const double tol = 1e-6 * std::max(std::abs(expected), 1e-12) + 1e-12;
  EXPECT_NEAR(actual, expected, tol) << what;
}

void expectMatchesReference(const eval::EvalResult& r, const ReferenceRow& ref,
                            const std::string& name) {
  EXPECT_EQ(r.n_est, static_cast<std::size_t>(ref.number("n_est_rows"))) << name;
  EXPECT_EQ(r.n_matched, static_cast<std::size_t>(ref.number("n_matched"))) << name;
  expectRelNear(r.gt_length_m, ref.number("gt_len_m"), name + " gt_len_m");
  expectRelNear(r.ate_trans_m.rmse, ref.number("ate_trans_rmse"), name + " ate rmse");
  expectRelNear(r.ate_trans_m.mean, ref.number("ate_trans_mean"), name + " ate mean");
  expectRelNear(r.ate_trans_m.median, ref.number("ate_trans_median"), name + " ate median");
  expectRelNear(r.ate_trans_m.std, ref.number("ate_trans_std"), name + " ate std");
  expectRelNear(r.ate_trans_m.min, ref.number("ate_trans_min"), name + " ate min");
  expectRelNear(r.ate_trans_m.max, ref.number("ate_trans_max"), name + " ate max");
  expectRelNear(r.ate_rot_deg.rmse, ref.number("ate_rot_rmse_deg"), name + " rot rmse");
  ASSERT_EQ(r.relative.size(), 5U);
  for (int d = 0; d < 5; ++d) {
    const std::string p = "d" + std::to_string(d) + "_";
    const auto& rel = r.relative[static_cast<std::size_t>(d)];
    const std::string what = name + " " + p;
    expectRelNear(rel.errors.distance_m, ref.number(p + "m"), what + "m");
    EXPECT_EQ(rel.trans_m.num_samples, static_cast<std::size_t>(ref.number(p + "n"))) << what;
    expectRelNear(rel.trans_m.mean, ref.number(p + "trans_mean"), what + "trans_mean");
    expectRelNear(rel.trans_m.median, ref.number(p + "trans_median"), what + "trans_median");
    expectRelNear(rel.trans_m.rmse, ref.number(p + "trans_rmse"), what + "trans_rmse");
    expectRelNear(rel.trans_m.max, ref.number(p + "trans_max"), what + "trans_max");
    expectRelNear(rel.trans_perc.mean, ref.number(p + "transperc_mean"), what + "transperc");
    expectRelNear(rel.yaw_deg.mean, ref.number(p + "yaw_mean_deg"), what + "yaw");
    expectRelNear(rel.rot_deg_per_m.mean, ref.number(p + "rotdegpm_mean"), what + "rotdegpm");
  }
}

TEST(RpgReference, ReproducesEveryFigureOfAllTwentyRuns) {
  WALKVIO_REQUIRE_FIXTURE(kFixture / "reference_summary.csv");
  const auto reference = readReference();
  ASSERT_EQ(reference.size(), 20U);
  std::map<std::string, std::vector<StampedPose>> gt_cache;
  for (const ReferenceRow& ref : reference) {
    const std::string gt_path = (estimateFolder(ref) / "stamped_groundtruth.txt").string();
    if (!gt_cache.count(gt_path)) gt_cache[gt_path] = io::readTumTrajectory(gt_path);
    const auto est = io::readTumTrajectory(estimateFile(ref).string());
    const eval::EvalResult r = eval::evaluate(gt_cache[gt_path], est);
    expectMatchesReference(r, ref, estimateFile(ref).filename().string());
  }
}

TEST(RpgReference, EurocCsvGroundTruthGivesTheSameAnswer) {
  WALKVIO_REQUIRE_FIXTURE(kFixture / "reference_summary.csv");
  const auto reference = readReference();
  ASSERT_FALSE(reference.empty());
  const ReferenceRow& ref = reference.front();
  const auto gt = io::readTumTrajectory((estimateFolder(ref) / "stamped_groundtruth.txt").string());
  // Write the ground truth as a EuRoC dataset folder (17 columns, ns, w-first quaternion).
  const fs::path dir = testing::makeTempDir("euroc_gt") / "mav0" / "state_groundtruth_estimate0";
  fs::create_directories(dir);
  {
    std::FILE* f = std::fopen((dir / "data.csv").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fprintf(f,
                 "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], "
                 "q_RS_y [], q_RS_z [], v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], "
                 "b_w_RS_S_x [rad s^-1], b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], "
                 "b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], b_a_RS_S_z [m s^-2]\n");
    for (const StampedPose& s : gt) {
      const auto& p = s.T_world_body.translation();
      const auto& q = s.T_world_body.quaternion();
      std::fprintf(f, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,0,0,0,0,0,0,0,0,0\n",
                   static_cast<long long>(s.t_ns), p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z());
    }
    std::fclose(f);
  }
  const auto est = io::readTumTrajectory(estimateFile(ref).string());
  const auto gt_euroc = io::readTrajectory(dir.parent_path().parent_path().string());
  ASSERT_EQ(gt_euroc.size(), gt.size());
  expectMatchesReference(eval::evaluate(gt_euroc, est), ref, "euroc csv");
  // The estimate as a TUM file we wrote ourselves gives the same answer too.
  const fs::path est_copy = dir.parent_path() / "est.tum";
  io::writeTumTrajectory(est_copy.string(), est);
  expectMatchesReference(eval::evaluate(gt_euroc, io::readTrajectory(est_copy.string())), ref,
                         "rewritten tum");
}

}  // namespace
}  // namespace walkvio
