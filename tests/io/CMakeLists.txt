walkvio_add_test(test_io
  SOURCES test_trajectory_io.cpp test_estimator_config.cpp
  DEPS walkvio::io)
