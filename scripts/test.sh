#!/usr/bin/env bash
# The test suite, as CI runs it (.ci/run):
#   1. one clang build of the library, the apps, the tests and the fuzz targets with
#      AddressSanitizer and UBSan (-O2 -g1 -DNDEBUG, CMake's RelWithDebInfo with line tables only;
#      any report fails the test that raised it) in build-ci; the benchmarks are left out;
#   2. the whole ctest suite in it (with the ROS1 tests when the ROS libraries are installed);
#   3. every text parser fuzzed from its seed corpus for a fixed number of inputs from a fixed
#      seed (libFuzzer; the fuzz targets come from the same build; any crash, leak or timeout
#      fails). Fixed, so that CI judges the change and not the luck of a time-bounded search:
#      open-ended fuzzing is `bash scripts/fuzz.sh <seconds>`, and what it finds becomes a seed.
# Usage: bash scripts/test.sh [--release] [build-dir]
#   --release: the same suite in a plain Release build (build/, GCC), without the sanitizers
#              and the fuzz stage; what the benchmarks and the main job run.
# WALKVIO_FUZZ_RUNS sets the inputs per fuzz target (default 25000, seed WALKVIO_FUZZ_SEED=1;
# 0 skips the stage);
# WALKVIO_ASAN_STACK_RETURN=1 adds ASan's stack-use-after-return check (slower).
set -euo pipefail
cd "$(dirname "$0")/.."
release=0
if [ "${1:-}" = "--release" ]; then release=1; shift; fi
jobs="$(nproc 2>/dev/null || echo 2)"
start=$(date +%s)

if [ "$release" -eq 1 ]; then
  build="${1:-build}"
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
  cmake --build "$build" -j "$jobs"
  ctest --test-dir "$build" --output-on-failure -j "$jobs"
  echo "test: release suite passed in $(( $(date +%s) - start )) s"
  exit 0
fi

build="${1:-build-ci}"
# -O2 rather than -O1: at -O1 clang leaves Eigen's coefficient accessors as calls. -DNDEBUG as
# in Release (the library has no assert; Eigen's would only slow the instrumented tests).
# lld links the ~45 executables in a third of ld's time.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld \
  -DWALKVIO_SANITIZE=ON -DWALKVIO_FUZZ=ON -DWALKVIO_BUILD_BENCH=OFF \
  -DPython3_EXECUTABLE=/usr/bin/python3
cmake --build "$build" -j "$jobs"
built=$(date +%s)
echo "test: sanitized build in $((built - start)) s"

# malloc_context_size=5: allocation stacks 5 frames deep in reports (default 30); recording 30
# frames at every malloc made the estimator tests 1.5x slower. Stack use after return costs
# another 15-20 % and is off within the 30 min budget: WALKVIO_ASAN_STACK_RETURN=1 turns it on.
stack_return="${WALKVIO_ASAN_STACK_RETURN:-0}"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=${stack_return}:check_initialization_order=1:malloc_context_size=5"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900
tested=$(date +%s)
echo "test: whole suite clean under ASan + UBSan in $((tested - built)) s"

fuzz_runs="${WALKVIO_FUZZ_RUNS:-25000}"
if [ "$fuzz_runs" -gt 0 ]; then
  WALKVIO_FUZZ_BUILD="$build" WALKVIO_FUZZ_RUNS="$fuzz_runs" bash scripts/fuzz.sh
fi
echo "test: all stages passed in $(( $(date +%s) - start )) s"
