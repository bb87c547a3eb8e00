// libFuzzer target: leg0/joint_states.csv (io::readLegData with a 12-joint robot order). Kept
// rows have 12 finite positions within 2 pi and strictly increasing stamps.
#include <cmath>

#include "fuzz_input.hpp"
#include "walkvio/core/math.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/leg_data.hpp"

namespace {

std::vector<std::string> jointOrder() {
  std::vector<std::string> order;
  for (const char* leg : {"LF", "RF", "LH", "RH"}) {
    for (const char* joint : {"HAA", "HFE", "KFE"}) order.push_back(std::string(leg) + "_" + joint);
  }
  return order;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  walkvio::fuzz::quietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walkvio;
  fuzz::writeInput("mav0/leg0/joint_states.csv", data, size);
  const std::vector<std::string> order = jointOrder();
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS({
    const auto legs = io::readLegData((fuzz::scratchDir() / "mav0").string(), order);
    fuzz::require(legs.has_value(), "leg0 folder not found");
    for (std::size_t i = 0; i < legs->joints.size(); ++i) {
      const JointState& s = legs->joints[i];
      fuzz::require(s.position_rad.size() == 12, "wrong joint count");
      fuzz::require(s.position_rad.allFinite() && s.position_rad.cwiseAbs().maxCoeff() <= 2 * kPi,
                    "joint position not finite or beyond 2 pi");
      fuzz::require(s.velocity_rad_s.size() == 0 || s.velocity_rad_s.size() == 12,
                    "wrong velocity count");
      fuzz::require(s.velocity_rad_s.allFinite(), "joint velocity not finite");
      fuzz::require(i == 0 || s.t_ns > legs->joints[i - 1].t_ns, "joint stamps not increasing");
    }
  })
  return 0;
}
