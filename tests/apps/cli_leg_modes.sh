#!/usr/bin/env bash
# End to end through the CLI: `walkvio run` in every leg mode on short generated
# sequences, and leg-inertial on the go2 MuJoCo fixture (contact from foot forces), each with an
# ATE bound; a leg mode on a dataset without leg0/ and vio on one without cameras are errors.
set -u
bin="$1"; go2="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# ate_rmse_m and its ratio to the ground-truth length, from an eval JSON
ate() { /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d['ate_rmse_m'])" "$1"; }
below() { /usr/bin/python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < float(sys.argv[2]) else 1)" "$1" "$2"; }

# ATE-bounded runs take config/bench_deterministic.yaml (the defaults, the solver bound by its
# iteration count only): with the 40 ms wall-time budget a slow machine (or a sanitizer build)
# stops solves early and gets another trajectory.
det="$(cd "$(dirname "$0")/../.." && pwd)/config/bench_deterministic.yaml"
"$bin" sim --path circle --motion large --seconds 8 --seed 11 --out "$dir/cam" > /dev/null 2>&1 || fail "sim"
for mode in vio-leg walk-vio; do
  "$bin" run --dataset "$dir/cam" --mode "$mode" --config "$det" --out "$dir/$mode.tum" --stats "$dir/$mode.json" \
    2> "$dir/$mode.log" || { cat "$dir/$mode.log"; fail "run --mode $mode"; }
  "$bin" eval --gt "$dir/cam" --est "$dir/$mode.tum" --json "$dir/$mode.eval.json" > /dev/null || fail "eval $mode"
  e=$(ate "$dir/$mode.eval.json"); echo "$mode: ATE rmse $e m"
  below "$e" 0.02 || fail "$mode ATE $e m >= 0.02 m"
  grep -q '"leg_factors": [1-9]' "$dir/$mode.json" || fail "$mode: no leg factor in the stats"
done

"$bin" sim --path square --motion small --seconds 15 --seed 12 --no-images --out "$dir/blind" > /dev/null 2>&1 || fail "sim --no-images"
"$bin" run --dataset "$dir/blind" --mode leg-inertial --config "$det" --out "$dir/li.tum" 2> "$dir/li.log" || { cat "$dir/li.log"; fail "leg-inertial"; }
"$bin" eval --gt "$dir/blind" --est "$dir/li.tum" --json "$dir/li.eval.json" > /dev/null || fail "eval leg-inertial"
e=$(ate "$dir/li.eval.json"); echo "leg-inertial (generated, 15 s): ATE rmse $e m"
below "$e" 0.1 || fail "leg-inertial ATE $e m"   # 3 % of the ~5 m walked would be 0.15 m
if "$bin" run --dataset "$dir/blind" --mode vio --out "$dir/x.tum" 2> "$dir/err.txt"; then fail "vio without cameras accepted"; fi
grep -q "no cameras" "$dir/err.txt" || fail "error does not say the cameras are missing"

if [ -d "$go2" ]; then
  "$bin" run --dataset "$go2" --mode leg-inertial --config "$det" --out "$dir/go2.tum" 2> "$dir/go2.log" || { cat "$dir/go2.log"; fail "go2 leg-inertial"; }
  "$bin" eval --gt "$go2" --est "$dir/go2.tum" --json "$dir/go2.eval.json" > /dev/null || fail "eval go2"
  e=$(ate "$dir/go2.eval.json"); echo "go2 leg-inertial: ATE rmse $e m over 2.70 m"
  below "$e" 0.135 || fail "go2 ATE $e m >= 5 % of the 2.70 m path"   # measured 0.048 m
else
  echo "go2 fixture $go2 absent: that part skipped"
fi
rm -rf "$dir/cam/mav0/leg0"
if "$bin" run --dataset "$dir/cam" --mode vio-leg --out "$dir/x.tum" 2> "$dir/err.txt"; then fail "vio-leg without leg0 accepted"; fi
grep -q "leg0" "$dir/err.txt" || fail "error does not name leg0"
echo "ok"
