// libFuzzer target: walking-motion profiles (sim::parseMotionProfile).
#include "fuzz_input.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/sim/motion_profile_yaml.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  walkvio::fuzz::quietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walkvio;
  const std::string text(reinterpret_cast<const char*>(data), size);
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS(sim::parseMotionProfile(text, "motion.yaml"))
  return 0;
}
