// libFuzzer target: the sensor.yaml files of a dataset, the same bytes as cam0 (EuRoC and
// VINS-Fusion camera readers), imu0 (noise densities) and leg0 (io::readLegSensorInfo). A camera
// that was read either makes a CameraModel or is refused with InvalidArgument.
#include "fuzz_input.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/leg_data.hpp"
#include "walkvio/odometry/camera_yaml.hpp"
#include "walkvio/odometry/imu_noise_yaml.hpp"

namespace {

void checkCamera(const walkvio::vision::CameraCalibration& calibration) {
  try {
    const walkvio::vision::CameraModel model(calibration.intrinsics);
    (void)model;
  } catch (const walkvio::InvalidArgument&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  walkvio::fuzz::quietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walkvio;
  const std::string cam = fuzz::writeInput("mav0/cam0/sensor.yaml", data, size);
  const std::string imu = fuzz::writeInput("mav0/imu0/sensor.yaml", data, size);
  fuzz::writeInput("mav0/leg0/sensor.yaml", data, size);
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS(checkCamera(odometry::readEurocCameraYaml(cam)))
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS(checkCamera(odometry::readVinsCameraYaml(cam)))
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS(odometry::readEurocImuNoise(imu))
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS(io::readLegSensorInfo((fuzz::scratchDir() / "mav0").string()))
  return 0;
}
