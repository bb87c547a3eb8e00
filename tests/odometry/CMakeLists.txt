# The odometry module: Config and its loader, the modes, the readers of other modules' types
# (camera calibration, robot config, IMU noise), the frame prefetcher and the pipeline.
walkvio_add_test(test_odometry
  SOURCES
    test_config_loader.cpp
    test_config_defaults.cpp
    test_config_loader_nulls.cpp
    test_yaml_keys.cpp
    test_camera_yaml.cpp
    test_robot_config_yaml.cpp
    test_imu_noise_yaml.cpp
    test_frame_prefetcher.cpp
    test_shipped_robot_configs.cpp
  DEPS walkvio::odometry walkvio::sim)
target_include_directories(test_odometry PRIVATE ${PROJECT_SOURCE_DIR}/tests)

walkvio_add_test(test_vio_pipeline_threaded
  SOURCES test_vio_pipeline_threaded.cpp
  DEPS walkvio::odometry walkvio::sim COST 90)

# The behaviour lock of the run loop: every mode's trajectory byte for byte against
# golden_trajectories.<compiler>.sha256 (cli_golden_trajectories.sh says how to regenerate it).
add_test(NAME cli_golden_trajectories
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_golden_trajectories.sh $<TARGET_FILE:walkvio>
          ${PROJECT_SOURCE_DIR}/../shared/fixtures/euroc_v101_micro ${CMAKE_CXX_COMPILER_ID})
set_tests_properties(cli_golden_trajectories PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 COST 120)
