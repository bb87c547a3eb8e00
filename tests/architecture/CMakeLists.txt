# The module graph of docs/layers.md: no library module links or includes upward.
add_test(NAME check_layers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME check_layers_self_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_self_test.sh)
