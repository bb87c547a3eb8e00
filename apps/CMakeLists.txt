find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# The bench's matplotlib script is embedded into the binary so it needs no data files.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/bench_plots.py WALKVIO_BENCH_PLOTS_SCRIPT)
configure_file(bench_plots_script.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/bench_plots_script.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS bench_plots.py)

add_executable(walkvio main.cpp cmd_eval.cpp cmd_sim.cpp cmd_run.cpp cmd_bench.cpp run_stats.cpp
  sim_sequence.cpp bench_runner.cpp bench_aggregate.cpp bench_report.cpp bench_json.cpp
  bench_plots.cpp)
target_include_directories(walkvio PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(walkvio PRIVATE
  walkvio::core walkvio::eval walkvio::io walkvio::sim walkvio::estimator
  CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(walkvio PRIVATE WALKVIO_VERSION="${PROJECT_VERSION}"
  WALKVIO_DATA_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
walkvio_target_settings(walkvio)
