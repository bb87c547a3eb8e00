# Command-line contract tests: run the walkvio binary like a user and a script would.
add_test(NAME cli_contract
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract.sh $<TARGET_FILE:walkvio>)
add_test(NAME cli_eval_fixture
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_eval_fixture.sh $<TARGET_FILE:walkvio>
          ${PROJECT_SOURCE_DIR}/../shared/fixtures/rpg_euroc_mh04)
set_tests_properties(cli_eval_fixture PROPERTIES SKIP_RETURN_CODE 77)
