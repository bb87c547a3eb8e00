// libFuzzer target: EuRoC image lists <cam>/data.csv (io::readEurocImageList and the stereo
// pairing against a fixed cam1 list). Listed stamps strictly increase; paired frames have both
// files.
#include "fuzz_input.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/euroc_images.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  using walkvio::fuzz::writeText;
  walkvio::fuzz::quietLogs();
  for (const char* cam : {"cam0", "cam1"}) {
    for (const char* stamp : {"1000", "2000", "3000"}) {
      writeText(std::string("mav0/") + cam + "/data/" + stamp + ".png", "not a png");
    }
  }
  writeText("mav0/cam1/data.csv", "#timestamp [ns],filename\n1000,1000.png\n2000,2000.png\n");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walkvio;
  fuzz::writeInput("mav0/cam0/data.csv", data, size);
  const std::string mav0 = (fuzz::scratchDir() / "mav0").string();
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS({
    const io::ImageList list = io::readEurocImageList(mav0 + "/cam0");
    for (std::size_t i = 1; i < list.images.size(); ++i) {
      fuzz::require(list.images[i].t_ns > list.images[i - 1].t_ns, "image stamps not increasing");
    }
    const io::StereoImageList stereo = io::readEurocStereoImages(mav0);
    fuzz::require(stereo.frames.size() <= 2, "more stereo frames than cam1 images");
  })
  return 0;
}
