// libFuzzer target: `walkvio run --config` files, ours and VINS-Fusion's (io::loadEstimatorConfig).
#include "fuzz_input.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/estimator_config.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  walkvio::fuzz::quietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walkvio;
  const std::string path = fuzz::writeInput("estimator.yaml", data, size);
  estimator::EstimatorOptions options;
  vision::TrackerOptions tracker;
  legs::ContactOptions contact;
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS(io::loadEstimatorConfig(path, options, tracker, &contact))
  return 0;
}
