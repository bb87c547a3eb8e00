walkvio_add_test(test_io
  SOURCES test_trajectory_io.cpp test_leg_data.cpp test_imu_csv.cpp
  DEPS walkvio::io walkvio::legs walkvio::odometry)
