walkvio_add_test(test_imu
  SOURCES test_preintegration.cpp
  DEPS walkvio::imu)
