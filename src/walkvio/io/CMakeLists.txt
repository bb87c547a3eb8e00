find_package(yaml-cpp REQUIRED)
walkvio_add_library(io
  SOURCES
    text_table.cpp
    trajectory_io.cpp
  PUBLIC_DEPS walkvio::core
  PRIVATE_DEPS yaml-cpp)
