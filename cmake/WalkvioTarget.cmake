# Per-target build settings: warnings as errors, no fast-math, C++17.
# Every target of the project goes through one of these helpers, never through global flags.

function(walkvio_target_settings target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual
    -Wcast-align -Wunused -Wnull-dereference -Wformat=2 -Werror
    # Bit-for-bit reproducibility of generated data: no contraction into FMA,
    # no fast-math anywhere.
    -ffp-contract=off -fno-fast-math)
  # Sanitized builds: every walkvio object is instrumented; the link flags travel to the
  # executables through the static libraries' interface.
  if(WALKVIO_SANITIZE OR WALKVIO_FUZZ)
    target_compile_options(${target} PRIVATE
      -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
  # Fuzz builds: coverage instrumentation for libFuzzer in the code the fuzz targets reach
  # (tests/fuzz adds it to its parser library; the fuzz executables add -fsanitize=fuzzer,
  # which brings libFuzzer's main). Not everywhere: in a tree that also builds the tests
  # (scripts/test.sh) the counters would slow every instrumented test.
  if(WALKVIO_FUZZ AND target MATCHES "^walkvio_(core|eval|fuzz_.*)$")
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# walkvio_add_library(<module> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates walkvio_<module> with alias walkvio::<module>; headers live under src/ as
# <walkvio/<module>/...>.
function(walkvio_add_library module)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target walkvio_${module})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(walkvio::${module} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  walkvio_target_settings(${target})
endfunction()

# walkvio_add_test(<name> SOURCES ... DEPS ... [COST seconds]): one GoogleTest executable,
# registered with CTest. Tests run from the source tree's tests/ folder so fixtures are found at
# ../shared relative to the repository root (WALKVIO_SHARED_DIR overrides). COST (about a test's
# seconds in the sanitized CI build) makes ctest start the long ones first, so that -j2 does not
# end on one long test with a core idle.
function(walkvio_add_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    WALKVIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  walkvio_target_settings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "WALKVIO_SOURCE_DIR=${PROJECT_SOURCE_DIR}" COST ${ARG_COST})
endfunction()
