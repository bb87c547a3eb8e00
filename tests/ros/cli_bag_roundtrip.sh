#!/usr/bin/env bash
# A generated sequence written as a bag and read back gives the same trajectory as the
# folder, byte for byte (deterministic solver config): `sim --bag` (raw mono8, lz4), `convert`
# folder -> bag (png CompressedImage), and that bag converted back to a folder. (bz2 chunks:
# cli_bag_errors.sh, on a shorter sequence.)
set -u
bin="$1"
src="$(cd "$(dirname "$0")/../.." && pwd)"
cfg="$src/config/bench_deterministic.yaml"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$bin" sim --path circle --motion large --seconds 5 --seed 21 --out "$dir/seq" --bag "$dir/seq.bag" \
  > "$dir/sim.log" 2>&1 || { cat "$dir/sim.log"; fail "sim --bag"; }
[ -f "$dir/seq.ros.yaml" ] && [ -f "$dir/seq.calib/cam0/sensor.yaml" ] || fail "no ros config / calibration beside the bag"
run() {  # run <dataset> <out> [extra args]
  local d="$1" o="$2"; shift 2
  "$bin" run --dataset "$d" --mode walk-vio --config "$cfg" --out "$o" "$@" 2> "$o.log" \
    || { cat "$o.log"; fail "run $d"; }
}
run "$dir/seq" "$dir/folder.tum"
run "$dir/seq.bag" "$dir/bag.tum"
[ "$(wc -l < "$dir/folder.tum")" -gt 50 ] || fail "folder run: too few poses"
cmp "$dir/folder.tum" "$dir/bag.tum" || fail "bag (raw, lz4) trajectory differs from the folder's"
echo "sim --bag (mono8, lz4): identical, $(wc -l < "$dir/bag.tum") poses"

"$bin" convert --in "$dir/seq" --out "$dir/png.bag" --png-images \
  > /dev/null 2>&1 || fail "convert folder -> bag"
/usr/bin/python3 - "$dir/png.bag" <<'PY' || fail "png.bag is not lz4 / CompressedImage"
import sys, rosbag
b = rosbag.Bag(sys.argv[1])
info = b.get_type_and_topic_info()
assert info.topics['/cam0/image_raw/compressed'].msg_type == 'sensor_msgs/CompressedImage'
assert b.get_compression_info().compression == 'lz4', b.get_compression_info()
PY
run "$dir/png.bag" "$dir/png.tum" --ros-config "$dir/png.ros.yaml"
cmp "$dir/folder.tum" "$dir/png.tum" || fail "bag (png) trajectory differs from the folder's"
echo "convert --png-images: identical"

"$bin" convert --in "$dir/png.bag" --out "$dir/back" > /dev/null 2>&1 || fail "convert bag -> folder"
run "$dir/back" "$dir/back.tum"
cmp "$dir/folder.tum" "$dir/back.tum" || fail "folder converted back from the bag differs"
cmp "$dir/seq/mav0/imu0/data.csv" "$dir/back/mav0/imu0/data.csv" || fail "imu0/data.csv changed in the round trip"
cmp "$dir/seq/mav0/leg0/joint_states.csv" "$dir/back/mav0/leg0/joint_states.csv" || fail "joint_states.csv changed"
"$bin" eval --gt "$dir/back" --est "$dir/bag.tum" > /dev/null || fail "eval against the converted ground truth"
echo "bag -> folder: identical trajectory and CSVs"
echo "ok"
