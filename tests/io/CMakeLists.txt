walkvio_add_test(test_io
  SOURCES test_trajectory_io.cpp
  DEPS walkvio::io)
