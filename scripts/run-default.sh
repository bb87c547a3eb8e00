#!/usr/bin/env bash
# The main job on the built-in default: builds walkvio, generates a 30 s circle walk with the large
# (NMPC-like) walking motion, runs the estimator in the paper's three modes on it (vio = the
# VINS-Fusion baseline, vio-leg = + leg factor with a fixed weight, walk-vio = + the
# walking-motion-adaptive weight) and prints the evaluation table of the three.
# Everything goes to out/default/ (dataset, trajectories, stats, eval JSON and plots).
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
"$walkvio" sim --path circle --motion large --seconds 30 --seed 1 --out "$out/circle_large" --force
for mode in vio vio-leg walk-vio; do
  "$walkvio" run --dataset "$out/circle_large" --mode "$mode" --out "$out/$mode.tum" \
    --stats "$out/${mode}_stats.json"
done
"$walkvio" eval --gt "$out/circle_large" --est "$out/vio.tum" --label vio \
  --est "$out/vio-leg.tum" --label vio-leg --est "$out/walk-vio.tum" --label walk-vio \
  --json "$out/eval.json" --plots "$out"
