find_package(nlohmann_json 3 REQUIRED)

# The matplotlib script is embedded into the library so the binary needs no data files.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot_eval.py WALKVIO_PLOT_SCRIPT)
configure_file(plot_eval_script.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/plot_eval_script.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS plot_eval.py)

walkvio_add_library(eval
  SOURCES
    statistics.cpp
    association.cpp
    alignment.cpp
    absolute_error.cpp
    relative_error.cpp
    evaluate.cpp
    report.cpp
    plots.cpp
    python_script.cpp
  PUBLIC_DEPS walkvio::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(walkvio_eval PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
