# libFuzzer targets of the text parsers (scripts/fuzz.sh; clang, WALKVIO_FUZZ=ON). Seed corpora:
# corpus/<target without the fuzz_ prefix>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "WALKVIO_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core)

# The parsers and the few sources of other modules they call, without the estimator, tracker,
# generator and renderer that walkvio::odometry and walkvio::sim also link: the fuzz build compiles
# ~25 files, not ~150.
set(src ${PROJECT_SOURCE_DIR}/src/walkvio)
add_library(walkvio_fuzz_parsers STATIC
  ${src}/io/text_table.cpp ${src}/io/imu_csv.cpp ${src}/io/euroc_images.cpp
  ${src}/io/leg_data.cpp ${src}/io/trajectory_io.cpp ${src}/io/opencv_yaml.cpp ${src}/io/yaml_reader.cpp
  ${src}/io/dataset_csv_headers.cpp ${src}/odometry/config_loader.cpp
  ${src}/odometry/robot_config_yaml.cpp ${src}/odometry/camera_yaml.cpp
  ${src}/odometry/imu_noise_yaml.cpp ${src}/sim/sim_config_yaml.cpp ${src}/sim/motion_profile_yaml.cpp
  ${src}/vision/camera_model.cpp ${src}/sim/motion_profile.cpp ${src}/sim/sensor_config.cpp
  ${src}/legs/contact_detector.cpp ${src}/estimator/adaptive_weight.cpp)
target_include_directories(walkvio_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(walkvio_fuzz_parsers PUBLIC walkvio::core walkvio::eval Eigen3::Eigen
  yaml-cpp ${OpenCV_LIBS})
walkvio_target_settings(walkvio_fuzz_parsers)

add_library(walkvio_fuzz_input STATIC fuzz_input.cpp)
target_link_libraries(walkvio_fuzz_input PUBLIC walkvio::core)
walkvio_target_settings(walkvio_fuzz_input)

function(walkvio_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE walkvio_fuzz_input walkvio_fuzz_parsers ${ARG_DEPS})
  walkvio_target_settings(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

walkvio_add_fuzzer(fuzz_imu_csv)
walkvio_add_fuzzer(fuzz_euroc_images)
walkvio_add_fuzzer(fuzz_leg_joint_states)
walkvio_add_fuzzer(fuzz_leg_contacts_forces)
walkvio_add_fuzzer(fuzz_ground_truth)
walkvio_add_fuzzer(fuzz_tum DEPS walkvio::eval)
walkvio_add_fuzzer(fuzz_estimator_config)
walkvio_add_fuzzer(fuzz_robot_config_yaml)
walkvio_add_fuzzer(fuzz_sensor_yaml)
walkvio_add_fuzzer(fuzz_sim_config_yaml)
walkvio_add_fuzzer(fuzz_motion_profile_yaml)
walkvio_add_fuzzer(fuzz_yaml_reader)
