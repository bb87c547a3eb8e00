#!/usr/bin/env bash
# Builds the whole project with GCC, AddressSanitizer and UBSan (-O2 -g1, benchmarks off)
# and runs the ctest suite; any ASan/LSan/UBSan report fails the test that raised it.
# Usage: bash scripts/test-sanitizers.sh [build-dir] [ctest args...]   (default build-asan, all)
#   e.g. bash scripts/test-sanitizers.sh build-asan -R 'test_io|test_vision|cli_faults'
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build-asan}"
shift || true
jobs="$(nproc 2>/dev/null || echo 2)"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
start=$(date +%s)
# -g1: line tables are enough for the sanitizers' stack traces and build faster than -g.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" \
  -DCMAKE_CXX_COMPILER=g++ \
  -DWALKVIO_SANITIZE=ON -DWALKVIO_BUILD_BENCH=OFF -DPython3_EXECUTABLE=/usr/bin/python3
cmake --build "$build" -j "$jobs"
built=$(date +%s)
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 1500 "$@"
echo "test-sanitizers: build $((built - start)) s, tests $(( $(date +%s) - built )) s"
