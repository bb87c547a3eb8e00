find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(walkvio main.cpp cmd_eval.cpp cmd_sim.cpp cmd_run.cpp run_stats.cpp)
target_link_libraries(walkvio PRIVATE
  walkvio::core walkvio::eval walkvio::io walkvio::sim walkvio::estimator
  CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(walkvio PRIVATE WALKVIO_VERSION="${PROJECT_VERSION}"
  WALKVIO_DATA_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
walkvio_target_settings(walkvio)
