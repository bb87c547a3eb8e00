#!/usr/bin/env bash
# Malformed bags give exit code 1 and a message naming the bag and the topic: a
# truncated file, a topic of the wrong message type, a missing topic, joint names the mapping
# does not find.
set -u
bin="$1"
det="$(cd "$(dirname "$0")/../.." && pwd)/config/bench_deterministic.yaml"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$bin" sim --path square --motion small --seconds 3 --seed 5 --out "$dir/seq" --bag "$dir/good.bag" \
  > /dev/null 2>&1 || fail "sim --bag"
expect_error() {  # expect_error <name> <pattern...> -- <run args...>
  local name="$1"; shift
  local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  shift
  "$bin" run --mode walk-vio --out "$dir/x.tum" "$@" 2> "$dir/$name.err"
  local rc=$?
  [ "$rc" -eq 1 ] || { cat "$dir/$name.err"; fail "$name: exit code $rc, expected 1"; }
  for p in "${patterns[@]}"; do
    grep -q -- "$p" "$dir/$name.err" || { cat "$dir/$name.err"; fail "$name: message lacks '$p'"; }
  done
  echo "$name: $(head -c 200 "$dir/$name.err" | tr '\n' ' ')"
}

# Truncated: the first half of the file (the index at the end is gone).
head -c $(( $(stat -c %s "$dir/good.bag") / 2 )) "$dir/good.bag" > "$dir/truncated.bag"
cp "$dir/good.ros.yaml" "$dir/truncated.ros.yaml"
expect_error truncated "truncated.bag" "not a readable bag" -- --dataset "$dir/truncated.bag"

# Not a bag at all.
echo "hello" > "$dir/text.bag"
expect_error not_a_bag "text.bag" -- --dataset "$dir/text.bag" --ros-config "$dir/good.ros.yaml"

# Wrong type: the IMU topic pointed at the joint states.
sed 's#imu: "/imu0"#imu: "/joint_states"#' "$dir/good.ros.yaml" > "$dir/wrong_type.yaml"
expect_error wrong_type "good.bag" "/joint_states" "sensor_msgs/JointState, expected sensor_msgs/Imu" -- \
  --dataset "$dir/good.bag" --ros-config "$dir/wrong_type.yaml"

# Missing topic: a camera topic the bag does not have.
sed 's#cam1: "/cam1/image_raw"#cam1: "/stereo/right"#' "$dir/good.ros.yaml" > "$dir/missing.yaml"
expect_error missing_topic "good.bag" "/stereo/right" "missing" -- \
  --dataset "$dir/good.bag" --ros-config "$dir/missing.yaml"

# Joint names the mapping does not find in the JointState messages.
cp "$dir/good.ros.yaml" "$dir/names.yaml"
printf 'joints:\n  names: [a, b, c, d, e, f, g, h, i, j, k, l]\n' >> "$dir/names.yaml"
expect_error joint_names "good.bag" "/joint_states" "no entry 'a'" -- \
  --dataset "$dir/good.bag" --ros-config "$dir/names.yaml"

# A ros config key that does not exist.
printf 'topic:\n  imu: /imu\n' > "$dir/bad_key.yaml"
expect_error bad_key "bad_key.yaml" "topic" "unknown key" -- --dataset "$dir/good.bag" --ros-config "$dir/bad_key.yaml"

# bz2 chunks read back: the same trajectory as the lz4 bag (and so as the folder).
"$bin" convert --in "$dir/seq" --out "$dir/bz2.bag" --compression bz2 > /dev/null 2>&1 || fail "convert --compression bz2"
/usr/bin/python3 -c "import sys, rosbag; c = rosbag.Bag(sys.argv[1]).get_compression_info().compression; sys.exit(0 if c == 'bz2' else 1)" \
  "$dir/bz2.bag" || fail "bz2.bag is not bz2-compressed"
"$bin" run --dataset "$dir/good.bag" --mode leg-inertial --config "$det" --out "$dir/lz4.tum" 2> /dev/null || fail "run lz4 bag"
"$bin" run --dataset "$dir/bz2.bag" --mode leg-inertial --config "$det" --out "$dir/bz2.tum" 2> /dev/null || fail "run bz2 bag"
cmp "$dir/lz4.tum" "$dir/bz2.tum" || fail "bz2 and lz4 bags give different trajectories"
echo "bz2 bag: same trajectory as lz4"

# Convert: neither side a bag.
if "$bin" convert --in "$dir/seq" --out "$dir/other" 2> "$dir/conv.err"; then fail "convert folder -> folder accepted"; fi
grep -q "must be a .bag" "$dir/conv.err" || fail "convert error does not say a .bag is needed"
echo "ok"
