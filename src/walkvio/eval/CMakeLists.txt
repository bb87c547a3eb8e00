find_package(nlohmann_json 3 REQUIRED)

walkvio_add_library(eval
  SOURCES
    statistics.cpp
    association.cpp
    alignment.cpp
    absolute_error.cpp
    relative_error.cpp
    evaluate.cpp
    report.cpp
  PUBLIC_DEPS walkvio::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
