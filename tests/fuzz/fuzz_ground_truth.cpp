// libFuzzer target: EuRoC state_groundtruth_estimate0/data.csv (io::readEurocGroundTruth and the
// format sniffing of io::readTrajectory). Stamps strictly increase; quaternions are unit.
#include <cmath>

#include "fuzz_input.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/trajectory_io.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  walkvio::fuzz::quietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walkvio;
  const std::string path =
      fuzz::writeInput("mav0/state_groundtruth_estimate0/data.csv", data, size);
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS({
    const std::vector<GroundTruthState> states = io::readEurocGroundTruth(path);
    for (std::size_t i = 0; i < states.size(); ++i) {
      fuzz::require(std::abs(states[i].T_world_body.quaternion().norm() - 1.0) < 1e-9,
                    "ground-truth quaternion not unit");
      fuzz::require(states[i].T_world_body.translation().allFinite() &&
                        states[i].v_world_body.allFinite(),
                    "ground truth not finite");
      fuzz::require(i == 0 || states[i].t_ns > states[i - 1].t_ns, "stamps not increasing");
    }
  })
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS(io::readTrajectory(fuzz::scratchDir().string()))
  return 0;
}
