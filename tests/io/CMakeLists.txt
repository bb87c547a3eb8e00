# The io readers and writers: tables, trajectories, IMU and leg CSVs, image lists, the strict
# YAML reader.
find_package(yaml-cpp REQUIRED)
walkvio_add_test(test_io
  SOURCES test_trajectory_io.cpp test_leg_data.cpp test_imu_csv.cpp test_yaml_reader.cpp
    test_euroc_images.cpp
  DEPS walkvio::io walkvio::legs walkvio::odometry yaml-cpp)
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR}/tests)
