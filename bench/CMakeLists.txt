# Google Benchmark micro benchmarks: one executable, sources added per module.
find_package(benchmark REQUIRED)

set(WALKVIO_BENCH_MICRO_SOURCES)
set(WALKVIO_BENCH_MICRO_DEPS walkvio::core)
if(TARGET walkvio_sim)
  list(APPEND WALKVIO_BENCH_MICRO_SOURCES bench_render.cpp)
  list(APPEND WALKVIO_BENCH_MICRO_DEPS walkvio::sim)
endif()
if(TARGET walkvio_vision AND TARGET walkvio_sim)
  list(APPEND WALKVIO_BENCH_MICRO_SOURCES bench_frontend.cpp)
  list(APPEND WALKVIO_BENCH_MICRO_DEPS walkvio::vision)
endif()

if(WALKVIO_BENCH_MICRO_SOURCES)
  add_executable(walkvio_bench_micro ${WALKVIO_BENCH_MICRO_SOURCES})
  target_link_libraries(walkvio_bench_micro PRIVATE ${WALKVIO_BENCH_MICRO_DEPS} benchmark::benchmark_main)
  walkvio_target_settings(walkvio_bench_micro)
endif()

# Back end (factors, preintegration, leg kinematics, whole windows on a generated walk): its own
# executable, as its window benchmarks take seconds per iteration.
if(TARGET walkvio_estimator AND TARGET walkvio_sim AND TARGET walkvio_odometry)
  add_executable(walkvio_bench_backend bench_backend.cpp)
  target_link_libraries(walkvio_bench_backend
    PRIVATE walkvio::estimator walkvio::sim walkvio::odometry benchmark::benchmark_main)
  target_compile_definitions(walkvio_bench_backend PRIVATE WALKVIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  walkvio_target_settings(walkvio_bench_backend)
endif()

# Dataset generator: whole sequences, so its own executable (minutes, not micro).
if(TARGET walkvio_sim AND TARGET walkvio_odometry)
  add_executable(walkvio_bench_sim bench_sim.cpp)
  target_link_libraries(walkvio_bench_sim PRIVATE walkvio::sim walkvio::odometry benchmark::benchmark_main)
  target_compile_definitions(walkvio_bench_sim PRIVATE WALKVIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  walkvio_target_settings(walkvio_bench_sim)
endif()
