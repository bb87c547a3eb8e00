#!/usr/bin/env bash
# Behaviour lock: every mode's trajectory on two short generated sequences and the EuRoC excerpt,
# with the deterministic config (the solver bound by its iteration count only), compared byte for
# byte with golden_trajectories.<compiler>.sha256. One file per compiler (CMake's compiler id: GNU
# for the Release build, Clang for the sanitized test build): the two may round a libm call or a
# constant fold differently. A refactoring must leave every line of both files as it is; a change
# that is meant to move the estimates regenerates them (with each compiler's build) and says why:
#   bash tests/odometry/cli_golden_trajectories.sh build/apps/walkvio ../shared/fixtures/euroc_v101_micro GNU --update
# Usage: cli_golden_trajectories.sh WALKVIO EUROC_FIXTURE COMPILER_ID [--update]
set -u
bin="$1"; euroc="$2"; compiler="$3"; update="${4:-}"
here="$(cd "$(dirname "$0")" && pwd)"
golden="$here/golden_trajectories.$compiler.sha256"
det="$here/../../config/bench_deterministic.yaml"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
if [ ! -f "$golden" ] && [ "$update" != "--update" ]; then
  echo "no golden file for compiler $compiler ($golden): skipped"; exit 77
fi

"$bin" sim --path circle --motion large --seconds 6 --seed 3 --out "$dir/circle_large" > /dev/null 2>&1 \
  || fail "sim circle_large"
"$bin" sim --path figure8 --motion small --seconds 6 --seed 4 --out "$dir/figure8_small" > /dev/null 2>&1 \
  || fail "sim figure8_small"
"$bin" sim --path square --motion small --seconds 6 --seed 5 --no-images --out "$dir/square_blind" > /dev/null 2>&1 \
  || fail "sim square_blind"

run() {  # run SEQUENCE_DIR NAME MODE
  "$bin" run --dataset "$1" --mode "$3" --config "$det" --out "$dir/$2.$3.tum" 2> "$dir/$2.$3.log" \
    || { cat "$dir/$2.$3.log"; fail "run $2 --mode $3"; }
  echo "$(sha256sum < "$dir/$2.$3.tum" | cut -d' ' -f1)  $2 $3" >> "$dir/actual.sha256"
}
for seq in circle_large figure8_small; do
  for mode in vio vio-leg walk-vio leg-inertial; do run "$dir/$seq" "$seq" "$mode"; done
done
run "$dir/square_blind" square_blind leg-inertial
if [ -d "$euroc" ]; then
  run "$euroc" euroc_v101_micro vio
else
  echo "EuRoC fixture $euroc absent: its line is not checked"
  grep -v euroc "$golden" > "$dir/golden.sha256"; golden="$dir/golden.sha256"
fi

if [ "$update" = "--update" ]; then
  cp "$dir/actual.sha256" "$here/golden_trajectories.$compiler.sha256"
  echo "updated $here/golden_trajectories.$compiler.sha256"; exit 0
fi
if ! diff "$golden" "$dir/actual.sha256"; then fail "trajectories differ from $golden (lines above: < golden, > now)"; fi
echo "ok: $(wc -l < "$dir/actual.sha256") trajectories bit-identical"
