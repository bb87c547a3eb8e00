#!/usr/bin/env bash
# Vision loss and failure recovery (docs/robustness.md), on one 14 s generated walk.
# 1. Camera blackout of 3 s: the images from 5 s to 8 s replaced by black frames (a covered lens)
# or by copies of the last good frame (a frozen driver), run in walk-vio. Each run must
#  - exit 0, log "vision lost ... continuing on IMU and legs" and "vision back",
#  - report status leg_inertial in the stats for frames in the blackout only,
#  - keep the whole-sequence ATE within 2x the uninterrupted run's,
#  - re-attach vision without a jump: no step between consecutive poses off the ground truth's
#    by more than 10 cm (cli_recovery_check.py).
# Without legs (vio) the same blackout is a failure: reset and re-initialization, logged.
# 2. Forced divergence: +20 m/s^2 on the accelerometer's x for 0.5 s from 5 s (an IMU glitch) in
# vio. The estimator must catch it, reset, defer the re-initialization until the IMU is sane
# again, re-initialize from the pose before the glitch and finish with ATE < 15 cm (without the
# recovery it ends metres off).
bin="$1"
source "$(dirname "$0")/cli_common.sh"

t0=5; t1=8  # blackout [s after the first frame]
"$bin" sim --path circle --motion small --seconds 14 --seed 5 --out "$dir/base" > "$dir/sim.log" 2>&1 \
  || { cat "$dir/sim.log"; echo "FAIL: sim"; exit 1; }
gt="$dir/base/mav0/state_groundtruth_estimate0/data.csv"
first=$(sed -n 2p "$dir/base/mav0/cam0/data.csv" | cut -d, -f1)
start_s=$(/usr/bin/python3 -c "print($first * 1e-9 + $t0)")
end_s=$(/usr/bin/python3 -c "print($first * 1e-9 + $t1)")
# Frames (data rows, from 0) of the blackout at 20 Hz.
k0=$((t0 * 20)); k1=$((t1 * 20 - 1))
: > "$dir/black.png"
edit "$dir/black.png" write-black-png 640 480

# run NAME MODE: walkvio run on $dir/NAME, trajectory NAME.tum, stats NAME.json, log NAME.log.
run() {
  "$bin" run --dataset "$dir/$1" --out "$dir/$1.tum" --mode "$2" --config "$det" --stats "$dir/$1.json" \
    > /dev/null 2> "$dir/$1.log"
  local code=$?
  [ "$code" -eq 0 ] || { fail "$1: exit $code"; tail -3 "$dir/$1.log"; return 1; }
  "$bin" eval --gt "$dir/base" --est "$dir/$1.tum" --json "$dir/$1.eval.json" > /dev/null 2>&1 \
    || { fail "$1: eval failed"; return 1; }
}
# blackout NAME KIND: a copy of base whose frames k0..k1 are black or frozen (both cameras).
blackout() {
  cp -al "$dir/base" "$dir/$1"
  for cam in cam0 cam1; do
    local d="$dir/$1/mav0/$cam/data" last
    last=$(sed -n "$((k0 + 1))p" "$dir/$1/mav0/$cam/data.csv" | cut -d, -f2 | tr -d '\r')
    cp "$d/$last" "$dir/$1.$cam.last.png"
    for k in $(seq "$k0" "$k1"); do
      local f; f=$(sed -n "$((k + 2))p" "$dir/$1/mav0/$cam/data.csv" | cut -d, -f2 | tr -d '\r')
      rm -f "$d/$f"
      if [ "$2" = black ]; then cp "$dir/black.png" "$d/$f"; else cp "$dir/$1.$cam.last.png" "$d/$f"; fi
    done
  done
}

run base walk-vio || exit 1
ref=$(ate "$dir/base.eval.json")
echo "uninterrupted walk-vio: ATE $ref m"
for kind in black frozen; do
  blackout "$kind" "$kind"
  run "$kind" walk-vio || continue
  e=$(ate "$dir/$kind.eval.json")
  grep -q "vision lost.*continuing on IMU and legs" "$dir/$kind.log" \
    || fail "$kind: no 'vision lost ... continuing on IMU and legs' in the log"
  grep -q "vision back" "$dir/$kind.log" || fail "$kind: no 'vision back' in the log"
  if grep -q "estimator reset" "$dir/$kind.log"; then
    fail "$kind: the estimator reset: $(grep -m1 'estimator reset' "$dir/$kind.log")"
  fi
  /usr/bin/python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) <= 2 * float(sys.argv[2]) else 1)" \
    "$e" "$ref" || fail "$kind: ATE $e m > 2 x $ref m"
  /usr/bin/python3 "$here/cli_recovery_check.py" "$gt" "$dir/$kind.tum" "$dir/$kind.json" \
    "$start_s" "$end_s" 0.10 | sed "s/^/$kind: /"
  [ "${PIPESTATUS[0]}" -eq 0 ] || fail "$kind: blackout check"
  echo "ok   $kind frames $t0-$t1 s: ATE $e m (uninterrupted $ref m, bound $(/usr/bin/python3 -c "print(2 * $ref)") m)"
done

# vio has no legs to fall back on: the blackout resets it, and it says so.
run black vio && {
  grep -q "estimator reset.*vision lost" "$dir/black.log" \
    && echo "ok   vio black: $(grep -m1 'estimator reset' "$dir/black.log" | cut -c1-140)" \
    || fail "vio black: no reset for lost vision in the log"
}

# Forced divergence: an accelerometer glitch.
cp -al "$dir/base" "$dir/glitch"
edit "$dir/glitch/mav0/imu0/data.csv" add-span 5000000000 5500000000 5 20.0
if run glitch vio; then
  e=$(ate "$dir/glitch.eval.json")
  grep -q "estimator reset #1" "$dir/glitch.log" || fail "glitch: no reset in the log"
  grep -q "initialization at .* deferred: mean specific force" "$dir/glitch.log" \
    || fail "glitch: re-initialization not deferred while the IMU is off"
  [ "$(grep -c "initialized at" "$dir/glitch.log")" -ge 2 ] || fail "glitch: no re-initialization"
  last=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['frames'][-1]['status'])" \
    "$dir/glitch.json")
  [ "$last" = tracking ] || fail "glitch: last frame $last, expected tracking"
  below "$e" 0.15 || fail "glitch: ATE $e m >= 0.15 m"
  echo "ok   IMU glitch: $(grep -m1 'estimator reset' "$dir/glitch.log" | cut -c11-90); re-initialized; ATE $e m < 0.15 m"
fi

[ "$failures" -eq 0 ] || { echo "$failures case(s) failed"; exit 1; }
echo "all recovery cases passed"
