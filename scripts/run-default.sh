#!/usr/bin/env bash
# The main job on the built-in default: builds walkvio, then evaluates the shipped example estimate
# against its ground truth and prints the table (plots and JSON go to out/example/).
# Usage: bash scripts/run-default.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 > /dev/null
cmake --build "$build" -j "$jobs" --target walkvio
out=out/example
mkdir -p "$out"
"$build/apps/walkvio" eval --gt examples/ground_truth.csv --est examples/estimate.tum \
  --label example --json "$out/eval.json" --plots "$out"
