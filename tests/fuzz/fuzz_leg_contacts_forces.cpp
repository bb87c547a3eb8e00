// libFuzzer target: leg0/contacts.csv and leg0/foot_forces.csv (the same bytes as both files,
// next to a fixed valid joint_states.csv). Kept rows strictly increase; forces are finite.
#include "fuzz_input.hpp"
#include "walkvio/core/errors.hpp"
#include "walkvio/io/leg_data.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  walkvio::fuzz::quietLogs();
  walkvio::fuzz::writeText("mav0/leg0/joint_states.csv",
                           "#timestamp [ns],LF_KFE,RF_KFE,LH_KFE,RH_KFE\n"
                           "1000,0.1,0.2,0.3,0.4\n2000,0.1,0.2,0.3,0.4\n");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walkvio;
  fuzz::writeInput("mav0/leg0/contacts.csv", data, size);
  fuzz::writeInput("mav0/leg0/foot_forces.csv", data, size);
  const std::vector<std::string> order{"LF_KFE", "RF_KFE", "LH_KFE", "RH_KFE"};
  const std::string mav0 = (fuzz::scratchDir() / "mav0").string();
  // Contacts first: a contacts error hides foot_forces, so the file is read alone as well.
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS({
    const auto legs = io::readLegData(mav0, order);
    fuzz::require(legs.has_value() && legs->joints.size() == 2, "fixed joint states not read");
    for (std::size_t i = 1; i < legs->contacts.size(); ++i) {
      fuzz::require(legs->contacts[i].t_ns > legs->contacts[i - 1].t_ns, "contact stamps");
    }
  })
  std::filesystem::remove(fuzz::scratchDir() / "mav0/leg0/contacts.csv");
  WALKVIO_FUZZ_EXPECT_INPUT_ERRORS({
    const auto legs = io::readLegData(mav0, order);
    fuzz::require(legs.has_value(), "leg0 folder not found");
    for (std::size_t i = 0; i < legs->forces.size(); ++i) {
      for (const auto& f : legs->forces[i].force_body_N) fuzz::require(f.allFinite(), "force");
      fuzz::require(i == 0 || legs->forces[i].t_ns > legs->forces[i - 1].t_ns, "force stamps");
    }
  })
  return 0;
}
