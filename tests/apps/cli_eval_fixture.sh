#!/usr/bin/env bash
# End to end: walkvio eval on a real rpg fixture estimate prints the table and writes JSON with the
# rpg tool's figure (ATE rmse 0.168780007 m for vislam_rp estimate 0); a missing file is an error.
set -u
bin="$1"; fixture="$2"
if [ ! -d "$fixture" ]; then echo "SKIP: fixture $fixture absent"; exit 77; fi
dir=$(mktemp -d)
f="$fixture/laptop_vislam_rp_MH_04"
"$bin" eval --gt "$f/stamped_groundtruth.txt" --est "$f/stamped_traj_estimate0.txt" \
  --label rp0 --json "$dir/e.json" > "$dir/table.txt" || { echo "FAIL: eval exited $?"; exit 1; }
grep -q "^rp0 .*0\.1688" "$dir/table.txt" || { echo "FAIL: table"; cat "$dir/table.txt"; exit 1; }
grep -q '"ate_rmse_m": 0.16878000' "$dir/e.json" || { echo "FAIL: json"; head "$dir/e.json"; exit 1; }
grep -q '"n_matched": 1347' "$dir/e.json" || { echo "FAIL: n_matched"; exit 1; }
if "$bin" eval --gt "$f/stamped_groundtruth.txt" --est "$dir/missing.txt" 2> "$dir/err.txt"; then
  echo "FAIL: missing estimate accepted"; exit 1
fi
grep -q "missing.txt" "$dir/err.txt" || { echo "FAIL: error does not name the file"; exit 1; }
rm -rf "$dir"
echo "ok"
