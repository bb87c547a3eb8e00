find_package(yaml-cpp REQUIRED)
walkvio_add_test(test_io
  SOURCES test_trajectory_io.cpp test_estimator_config.cpp test_leg_data.cpp test_imu_csv.cpp
    test_yaml_keys.cpp test_frame_prefetcher.cpp test_yaml_reader.cpp
  DEPS walkvio::io yaml-cpp)
