walkvio_add_test(test_core
  SOURCES test_time.cpp test_so3.cpp test_se3.cpp
  DEPS walkvio::core)
