#!/usr/bin/env bash
# A generated dataset moved to another machine (docs/real-logs.md): `walkvio sim` writes no absolute
# path, and every mode runs on a copy of the dataset in another folder with config/ and models/
# found only through WALKVIO_DATA_DIR (a copy of the two folders elsewhere). A dataset of an older
# version, whose leg0/sensor.yaml holds an absolute `urdf:` path, still runs.
bin="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"  # absolute: the runs cd elsewhere
source "$(dirname "$0")/cli_common.sh"
src_root="$(cd "$here/../.." && pwd)"

"$bin" sim --path circle --motion small --seconds 4 --seed 5 --out "$dir/made" > "$dir/sim.log" 2>&1 \
  || { cat "$dir/sim.log"; echo "FAIL: sim"; exit 1; }
mkdir -p "$dir/other/seq" "$dir/data"
cp -r "$dir/made/." "$dir/other/seq/"
rm -rf "$dir/made"
cp -r "$src_root/config" "$src_root/models" "$dir/data/"
seq="$dir/other/seq"

# No file of the dataset names the source tree, the scratch folder, or any absolute path in a YAML
# value (key: /..., key: "/...", - /...).
if hits=$(grep -rlF -e "$src_root" -e "$dir" "$seq"); then fail "absolute paths in: $hits"; fi
q="[\"']?"
if hits=$(grep -rnE --include='*.yaml' -e "^[^#]*:[[:space:]]*$q/" -e "^[[:space:]]*-[[:space:]]*$q/" "$seq"); then
  fail "YAML values with a leading '/': $hits"
fi
[ "$failures" -eq 0 ] && echo "ok   no absolute path in $(find "$seq" -type f | wc -l) files"

# run MODE ARGS...: exit 0 and a trajectory with poses, the source tree's config/ out of reach.
run() {
  local mode="$1"; shift
  (cd "$dir/other" && WALKVIO_DATA_DIR="$dir/data" "$bin" run --dataset seq --mode "$mode" \
     --out "$dir/$mode.tum" "$@") > /dev/null 2> "$dir/err.txt"
  local code=$?
  local n; n=$(grep -vc '^#' "$dir/$mode.tum" 2>/dev/null || echo 0)
  if [ "$code" -ne 0 ] || [ "$n" -lt 10 ]; then fail "$mode on the moved copy: exit $code, $n poses"; tail -3 "$dir/err.txt"; return; fi
  echo "ok   $mode on the moved copy -> exit 0, $n poses"
}
for mode in vio vio-leg walk-vio; do run "$mode" --max-seconds 2; done
run leg-inertial

# An older dataset: leg0/sensor.yaml with the absolute URDF path of the machine that made it.
echo "urdf: /nonexistent/machine/models/anymal_c.urdf" >> "$seq/mav0/leg0/sensor.yaml"
run leg-inertial

echo "cli_relocatable: $failures failure(s)"
[ "$failures" -eq 0 ]
