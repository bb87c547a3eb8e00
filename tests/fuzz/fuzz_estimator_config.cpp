// libFuzzer target: `walkvio run --config` files, ours and VINS-Fusion's (odometry::loadConfig).
#include "fuzz_input.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/odometry/config_loader.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  walkvio::fuzz::quietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walkvio;
  const std::string path = fuzz::writeInput("estimator.yaml", data, size);
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS(odometry::loadConfig(path))
  return 0;
}
