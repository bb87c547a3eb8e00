// libFuzzer target: EuRoC imu0/data.csv (io::readEurocImu). Kept samples are finite and strictly
// increasing in time.
#include <cmath>

#include "fuzz_input.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/imu_csv.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  walkvio::fuzz::quietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walkvio;
  const std::string path = fuzz::writeInput("mav0/imu0/data.csv", data, size);
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS({
    io::ImuReadReport report;
    const std::vector<ImuSample> samples = io::readEurocImu(path, &report);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      fuzz::require(samples[i].gyro_rad_s.allFinite() && samples[i].accel_m_s2.allFinite(),
                    "IMU sample not finite");
      fuzz::require(i == 0 || samples[i].t_ns > samples[i - 1].t_ns, "IMU stamps not increasing");
    }
  })
  return 0;
}
