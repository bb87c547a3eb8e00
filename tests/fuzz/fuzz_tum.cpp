// libFuzzer target: TUM trajectories (io::readTumTrajectory), and the evaluation (eval::evaluate)
// of what was read against itself and against a shifted copy: the eval module has no text parser
// of its own, its input is what this reader returns.
#include <cmath>

#include "fuzz_input.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/eval/evaluate.hpp"
#include "walkvio/io/trajectory_io.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  walkvio::fuzz::quietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walkvio;
  const std::string path = fuzz::writeInput("traj.tum", data, size);
  std::vector<StampedPose> poses;
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS(poses = io::readTumTrajectory(path))
  for (std::size_t i = 0; i < poses.size(); ++i) {
    fuzz::require(std::abs(poses[i].T_world_body.quaternion().norm() - 1.0) < 1e-9,
                  "TUM quaternion not unit");
    fuzz::require(i == 0 || poses[i].t_ns > poses[i - 1].t_ns, "TUM stamps not increasing");
  }
  if (poses.size() < 2) return 0;
  std::vector<StampedPose> shifted = poses;
  for (StampedPose& p : shifted) {
    p.T_world_body = Se3(p.T_world_body.quaternion(),
                         p.T_world_body.translation() + Eigen::Vector3d(0.1, -0.2, 0.3));
  }
  for (const auto align : {eval::AlignmentType::kPosYaw, eval::AlignmentType::kSim3,
                           eval::AlignmentType::kNone}) {
    eval::EvalOptions options;
    options.align = align;
    try {
      eval::evaluate(poses, shifted, options);
    } catch (const Error&) {  // nothing matched or a degenerate alignment: a stated failure
    }
  }
  return 0;
}
