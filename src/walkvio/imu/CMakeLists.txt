walkvio_add_library(imu
  SOURCES preintegration.cpp
  PUBLIC_DEPS walkvio::core)
