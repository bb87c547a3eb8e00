#!/usr/bin/env bash
# Configures, builds (Release) and runs the whole test suite (with the ROS1 tests when the ROS
# libraries are installed), then fuzzes every text parser for a bounded time (libFuzzer, clang,
# ASan + UBSan; any crash fails). Usage: bash scripts/test.sh [build-dir]
# WALKVIO_FUZZ_SECONDS sets the time per fuzz target (default 15; 0 skips the stage).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs"
fuzz_seconds="${WALKVIO_FUZZ_SECONDS:-15}"
if [ "$fuzz_seconds" -gt 0 ]; then
  bash scripts/fuzz.sh "$fuzz_seconds"
fi
