# The behaviour lock of the run loop: every mode's trajectory byte for byte against
# golden_trajectories.<compiler>.sha256 (cli_golden_trajectories.sh says how to regenerate it).
add_test(NAME cli_golden_trajectories
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_golden_trajectories.sh $<TARGET_FILE:walkvio>
          ${PROJECT_SOURCE_DIR}/../shared/fixtures/euroc_v101_micro ${CMAKE_CXX_COMPILER_ID})
set_tests_properties(cli_golden_trajectories PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 COST 120)
