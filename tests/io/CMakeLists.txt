walkvio_add_test(test_io
  SOURCES test_trajectory_io.cpp test_estimator_config.cpp test_leg_data.cpp
  DEPS walkvio::io)
