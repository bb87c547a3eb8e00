# The io readers and writers. test_camera_yaml, test_euroc_images, test_robot_config_yaml,
# test_motion_profile_yaml and test_sensors_yaml test the io loaders of the other modules' files.
find_package(yaml-cpp REQUIRED)
walkvio_add_test(test_io
  SOURCES test_trajectory_io.cpp test_estimator_config.cpp test_leg_data.cpp test_imu_csv.cpp
    test_yaml_keys.cpp test_frame_prefetcher.cpp test_yaml_reader.cpp test_camera_yaml.cpp
    test_euroc_images.cpp test_robot_config_yaml.cpp test_motion_profile_yaml.cpp
    test_sensors_yaml.cpp
  DEPS walkvio::io yaml-cpp)
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR}/tests)
