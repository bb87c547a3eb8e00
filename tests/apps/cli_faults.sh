#!/usr/bin/env bash
# Fault table of docs/robustness.md through the CLI: one short generated sequence, copied
# (hard links) per case, one fault injected, `walkvio run` on it. Each case asserts either
#   exit 1 and an error naming the file and its line or key, or
#   exit 0, a warning on stderr, and an ATE against ground truth below a bound.
# Image faults run vio (first 3 s); IMU and joint faults run leg-inertial (no image processing).
bin="$1"
source "$(dirname "$0")/cli_common.sh"

"$bin" sim --path circle --motion small --seconds 6 --seed 3 --out "$dir/base" > "$dir/sim.log" 2>&1 \
  || { cat "$dir/sim.log"; echo "FAIL: sim"; exit 1; }
m="$dir/case/mav0"  # the case's mav0, set up by fresh
fresh() { rm -rf "$dir/case" "$dir/out.tum"; cp -al "$dir/base" "$dir/case"; }
frame() { sed -n "$(( $1 + 1 ))p" "$m/cam0/data.csv" | cut -d, -f2 | tr -d '\r'; }  # file of frame N

# expect_error NAME PATTERN RUN-ARGS...: exit code 1 and PATTERN (grep -E) in the message.
expect_error() {
  local name="$1" pattern="$2"; shift 2
  "$bin" run --dataset "$dir/case" --out "$dir/out.tum" "$@" > /dev/null 2> "$dir/err.txt"
  local code=$?
  if [ "$code" -ne 1 ]; then fail "$name: exit $code, expected 1"; tail -3 "$dir/err.txt"; return; fi
  if ! grep -qE -- "$pattern" "$dir/err.txt"; then
    fail "$name: no /$pattern/ in the error"; tail -3 "$dir/err.txt"; return
  fi
  echo "ok   $name -> exit 1: $(grep -m1 -E -- "$pattern" "$dir/err.txt" | cut -c1-150)"
}
# expect_ok NAME WARNING-PATTERN ATE-BOUND-M RUN-ARGS...: exit 0, the warning, ATE below the bound.
expect_ok() {
  local name="$1" pattern="$2" bound="$3"; shift 3
  "$bin" run --dataset "$dir/case" --out "$dir/out.tum" --config "$det" "$@" > /dev/null 2> "$dir/err.txt"
  local code=$?
  if [ "$code" -ne 0 ]; then fail "$name: exit $code, expected 0"; tail -3 "$dir/err.txt"; return; fi
  if ! grep -qE -- "$pattern" "$dir/err.txt"; then
    fail "$name: no warning /$pattern/ on stderr"; tail -3 "$dir/err.txt"; return
  fi
  "$bin" eval --gt "$dir/base" --est "$dir/out.tum" --json "$dir/eval.json" > /dev/null 2>&1 \
    || { fail "$name: eval failed"; return; }
  local e; e=$(ate "$dir/eval.json")
  below "$e" "$bound" || { fail "$name: ATE $e m >= $bound m"; return; }
  echo "ok   $name -> exit 0, ATE $e m < $bound m: $(grep -m1 -E -- "$pattern" "$dir/err.txt" | cut -c1-120)"
}
vio=(--mode vio --max-seconds 3)
li=(--mode leg-inertial)

# --- images ---
fresh; f=$(frame 20); edit "$m/cam0/data/$f" truncate-bytes 0.3
expect_ok "corrupt image (truncated PNG)" "$f" 0.02 "${vio[@]}"
fresh; f=$(frame 20); rm "$m/cam1/data/$f"
expect_ok "missing image file" "no file|missing" 0.02 "${vio[@]}"
fresh; f=$(frame 20); edit "$m/cam1/data/$f" write-png 320 240
expect_ok "right image of the wrong size" "right image not used \(image size differs" 0.02 "${vio[@]}"
fresh; rm -f "$m"/cam0/data/*
expect_error "no image files at all" "error.*cam0.*no stereo images" "${vio[@]}"

# --- CSV syntax (IMU and joints) ---
fresh; edit "$m/imu0/data.csv" truncate-row 100
expect_error "truncated IMU CSV line" "imu0/data.csv:101:.*columns" "${li[@]}"
fresh; edit "$m/imu0/data.csv" set-field 100 3 0.0x1
expect_error "letters in an IMU number" "imu0/data.csv:101:.*column 3" "${li[@]}"
fresh; edit "$m/leg0/joint_states.csv" truncate-row 100
expect_error "truncated joint CSV line" "joint_states.csv:101:.*columns" "${li[@]}"
fresh; edit "$m/leg0/joint_states.csv" set-field 100 5 1.2.3
expect_error "letters in a joint number" "joint_states.csv:101:.*column 5" "${li[@]}"
fresh; edit "$m/cam0/data.csv" set-field 10 1 14x0
expect_error "letters in an image stamp" "cam0/data.csv:11" "${vio[@]}"

# --- a recording cut off mid-line (docs/real-logs.md): the last row is dropped with a warning ---
for file in imu0/data.csv leg0/joint_states.csv leg0/contacts.csv leg0/foot_forces.csv; do
  fresh; edit "$m/$file" cut-last-row 0.5
  expect_ok "cut-off last row of $file" "$file:[0-9]+: incomplete last row" 0.05 "${li[@]}"
done
fresh; edit "$m/cam0/data.csv" cut-last-row 0.3
expect_ok "cut-off last row of cam0/data.csv" "cam0/data.csv:[0-9]+: incomplete last row" 0.02 "${vio[@]}"
fresh; edit "$m/state_groundtruth_estimate0/data.csv" cut-last-row 0.5
"$bin" eval --gt "$dir/case" --est "$dir/base" > /dev/null 2> "$dir/err.txt"; code=$?
if [ "$code" -eq 0 ] && grep -qE "state_groundtruth_estimate0/data.csv:[0-9]+: incomplete last row" "$dir/err.txt"; then
  echo "ok   cut-off last row of the ground truth -> eval exit 0: $(grep -m1 incomplete "$dir/err.txt" | cut -c1-120)"
else fail "cut-off last row of the ground truth: eval exit $code"; tail -3 "$dir/err.txt"; fi

# --- estimates with repeated stamps (a relocalizing SLAM system) and cut-off estimates: eval ---
# expect_eval NAME EXIT PATTERN: `walkvio eval` of $dir/est.tum against the sequence.
expect_eval() {
  local name="$1" want="$2" pattern="$3"
  "$bin" eval --gt "$dir/base" --est "$dir/est.tum" > /dev/null 2> "$dir/err.txt"
  local code=$?
  if [ "$code" -ne "$want" ]; then fail "$name: eval exit $code, expected $want"; tail -3 "$dir/err.txt"; return; fi
  if ! grep -qE -- "$pattern" "$dir/err.txt"; then fail "$name: no /$pattern/ on stderr"; tail -3 "$dir/err.txt"; return; fi
  echo "ok   $name -> eval exit $want: $(grep -m1 -E -- "$pattern" "$dir/err.txt" | cut -c1-120)"
}
"$bin" run --dataset "$dir/base" --out "$dir/est0.tum" "${li[@]}" > /dev/null 2>&1 || fail "run for the eval cases"
cp "$dir/est0.tum" "$dir/est.tum"; edit "$dir/est.tum" duplicate-row 40; edit "$dir/est.tum" duplicate-row 80
expect_eval "repeated stamps in an estimate" 0 "est.tum: 2 row\(s\) repeat the stamp"
cp "$dir/est0.tum" "$dir/est.tum"; edit "$dir/est.tum" cut-last-row 0.5
expect_eval "cut-off last row of an estimate" 0 "est.tum:[0-9]+: incomplete last row"
cp "$dir/est0.tum" "$dir/est.tum"; edit "$dir/est.tum" truncate-row 40
expect_eval "truncated estimate line (not the last)" 1 "est.tum:4[0-9]:.*expected 8 columns"

# --- non-finite values ---
for v in nan inf -Inf; do
  fresh; edit "$m/imu0/data.csv" set-field 200 2 "$v"; edit "$m/imu0/data.csv" set-field 201 6 "$v"
  expect_ok "IMU $v" "imu0/data.csv:20[12]:.*non-finite" 0.05 "${li[@]}"
  fresh; edit "$m/leg0/joint_states.csv" set-field 300 4 "$v"
  expect_ok "joint $v" "joint_states.csv:301:.*non-finite" 0.05 "${li[@]}"
done

# --- stamps ---
for file in imu0/data.csv leg0/joint_states.csv; do
  fresh; edit "$m/$file" duplicate-row 150
  expect_ok "duplicate stamp in $file" "$file:15[12]:.*stamp" 0.05 "${li[@]}"
  fresh; edit "$m/$file" swap-rows 150
  expect_ok "out-of-order stamps in $file" "$file:15[12]:.*stamp" 0.05 "${li[@]}"
  fresh; edit "$m/$file" shift-stamp 150 1000000000000
  expect_ok "one stamp +1000 s in $file" "$file:151:.*stamp" 0.05 "${li[@]}"
  fresh; edit "$m/$file" shift-stamp 150 -1000000000000
  expect_ok "one stamp -1000 s in $file" "$file:151:.*stamp" 0.05 "${li[@]}"
done
fresh; edit "$m/imu0/data.csv" delete-span 2000000000 2500000000
expect_ok "IMU gap of 0.5 s (leg-inertial)" "imu0/data.csv:[0-9]+: gap of 0.5" 0.02 "${li[@]}"
expect_ok "IMU gap of 0.5 s (vio)" "imu0/data.csv:[0-9]+: gap of 0.5" 0.1 --mode vio --max-seconds 4

# --- leg data vs the robot model ---
fresh; edit "$m/leg0/joint_states.csv" drop-column RH_KFE
expect_error "joint count: a joint column missing" "joint_states.csv.*RH_KFE" "${li[@]}"
fresh; edit "$m/leg0/joint_states.csv" rename-column LF_HFE LF_HIP
expect_error "joint name not in the robot model" "joint_states.csv.*LF_HFE" "${li[@]}"
fresh; edit "$m/leg0/joint_states.csv" scale-columns 57.29577951308232 12
expect_error "joint angles in degrees" "joint_states.csv:2:.*degrees" "${li[@]}"

# --- configuration ---
fresh; printf 'estimator:\n  windw_size: 10\n' > "$dir/unknown.yaml"
expect_error "unknown config key" "unknown.yaml.*estimator.windw_size" "${li[@]}" --config "$dir/unknown.yaml"
fresh; printf 'estimator:\n  window_size: ten\n' > "$dir/typed.yaml"
expect_error "ill-typed config key" "typed.yaml.*estimator.window_size" "${li[@]}" --config "$dir/typed.yaml"
fresh; grep -v '^intrinsics' "$m/cam0/sensor.yaml" > "$dir/s.yaml"; rm "$m/cam0/sensor.yaml"; mv "$dir/s.yaml" "$m/cam0/sensor.yaml"
expect_error "missing key in cam0/sensor.yaml" "cam0/sensor.yaml.*intrinsics" "${vio[@]}"
fresh; sed 's/^gyroscope_noise_density:.*/gyroscope_noise_density: [1, 2]/' "$m/imu0/sensor.yaml" > "$dir/s.yaml"
rm "$m/imu0/sensor.yaml"; mv "$dir/s.yaml" "$m/imu0/sensor.yaml"
expect_error "ill-typed key in imu0/sensor.yaml" "imu0/sensor.yaml.*gyroscope_noise_density" "${li[@]}"
fresh; grep -v '^joint_order\|^ *LH_HAA' "$here/../../config/robots/anymal_c.yaml" \
  | sed 's#\.\./\.\./models#'"$here"'/../../models#' > "$dir/robot.yaml"
expect_error "missing key in the robot YAML" "robot.yaml.*joint_order" "${li[@]}" --robot "$dir/robot.yaml"

# --- dataset layout ---
mkdir -p "$dir/empty"
"$bin" run --dataset "$dir/empty" --out "$dir/out.tum" > /dev/null 2> "$dir/err.txt"; code=$?
if [ "$code" -eq 1 ] && grep -q "mav0" "$dir/err.txt"; then echo "ok   empty dataset folder -> exit 1: $(head -1 "$dir/err.txt")"; else fail "empty dataset folder: exit $code"; cat "$dir/err.txt"; fi
fresh; mv "$dir/case/mav0" "$dir/case/data"
expect_error "no mav0 folder" "mav0" "${li[@]}"
fresh; rm -rf "$m/imu0"
expect_error "no imu0 folder" "imu0" "${li[@]}"

echo "cli_faults: $failures failure(s)"
[ "$failures" -eq 0 ]
