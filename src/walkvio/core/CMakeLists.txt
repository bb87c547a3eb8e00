walkvio_add_library(core
  SOURCES time.cpp errors.cpp log.cpp so3.cpp se3.cpp
  PUBLIC_DEPS Eigen3::Eigen spdlog::spdlog)
