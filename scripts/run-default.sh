#!/usr/bin/env bash
# The main job on the built-in default: builds walkvio, generates a 30 s circle walk with the small
# (Champ-like) motion, runs the stereo-inertial estimator on it and prints the evaluation table.
# Everything goes to out/default/ (dataset, trajectory, stats, eval JSON and plots).
# Usage: bash scripts/run-default.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 > /dev/null
cmake --build "$build" -j "$jobs" --target walkvio
walkvio="$build/apps/walkvio"
out=out/default
mkdir -p "$out"
"$walkvio" sim --path circle --motion small --seconds 30 --seed 1 --out "$out/circle_small" --force
"$walkvio" run --dataset "$out/circle_small" --out "$out/vio.tum" --stats "$out/vio_stats.json"
"$walkvio" eval --gt "$out/circle_small" --est "$out/vio.tum" --label vio \
  --json "$out/eval.json" --plots "$out"
