#!/usr/bin/env bash
# Soak test: a 10-minute generated walk through `walk-vio` in the Release build, twice:
#   1. under LeakSanitizer (GCC's liblsan preloaded into the unmodified binary: no rebuild, about
#      1.5x slower): any leak at exit fails the run (exit 23);
#   2. plain, for the memory and latency figures: no reset, resident memory after the first
#      minute growing < 10 % to the end, and the per-minute median frame latency of the last
#      minute no more than 1.5x the second minute's.
# The sequence (4.6 GB of PNG) is generated once into DIR and reused.
# Usage: bash scripts/soak.sh [DIR] [build-dir]      (default $TMPDIR/walkvio-soak, build)
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${1:-${TMPDIR:-/tmp}/walkvio-soak}"
build="${2:-build}"
walkvio="$build/apps/walkvio"
lsan="$(gcc -print-file-name=liblsan.so)"
[ -x "$walkvio" ] || { echo "soak: $walkvio not built (cmake --build $build --target walkvio)"; exit 1; }
[ -e "$lsan" ] || { echo "soak: liblsan not found (gcc -print-file-name=liblsan.so)"; exit 1; }
if [ ! -f "$dir/data/mav0/cam0/data.csv" ]; then
  "$walkvio" sim --path circle --motion large --seconds 600 --seed 7 --out "$dir/data" --force
fi

echo "soak: 1/2 walk-vio under LeakSanitizer"
code=0
LD_PRELOAD="$lsan" LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp" \
  "$walkvio" run --mode walk-vio --dataset "$dir/data" --out "$dir/lsan.tum" \
  --stats "$dir/lsan.json" 2> "$dir/lsan.log" || code=$?
if [ "$code" -ne 0 ]; then
  tail -30 "$dir/lsan.log"
  echo "soak: FAILED under LeakSanitizer (exit $code; 23 is a leak report)"
  exit 1
fi
echo "soak: no leak; $(grep -o 'wrote.*' "$dir/lsan.log")"

echo "soak: 2/2 walk-vio plain"
"$walkvio" run --mode walk-vio --dataset "$dir/data" --out "$dir/plain.tum" \
  --stats "$dir/plain.json" 2> "$dir/plain.log" || { tail -30 "$dir/plain.log"; exit 1; }
"$walkvio" eval --gt "$dir/data" --est "$dir/plain.tum" | tail -1
/usr/bin/python3 - "$dir/plain.json" <<'PY'
import collections, json, statistics, sys
stats = json.load(open(sys.argv[1]))
frames = stats["frames"]
t0 = frames[0]["t_ns"]
minutes = collections.defaultdict(list)
for f in frames:
    minutes[int((f["t_ns"] - t0) * 1e-9 // 60)].append(f)
full = [m for m in sorted(minutes) if len(minutes[m]) >= 600]
print("minute  frames  total median [ms]  p99 [ms]  rss [MB]")
for m in full:
    total = sorted(f["total_ms"] for f in minutes[m])
    print(f"{m:6d}  {len(total):6d}  {statistics.median(total):17.2f}  "
          f"{total[int(0.99 * (len(total) - 1))]:8.2f}  {max(f['rss_mb'] for f in minutes[m]):8.1f}")
median = lambda m: statistics.median(f["total_ms"] for f in minutes[m])
growth = stats["rss_mb_peak"] / stats["rss_mb_after_60s"] - 1.0
print(f"resets {stats['resets']}, RSS after 60 s {stats['rss_mb_after_60s']:.1f} MB, peak "
      f"{stats['rss_mb_peak']:.1f} MB (+{100 * growth:.2f} %), real-time factor "
      f"{stats['real_time_factor']:.2f}")
failures = []
if stats["resets"] != 0: failures.append(f"{stats['resets']} resets")
if growth >= 0.10: failures.append(f"RSS grew {100 * growth:.1f} % after the first minute")
if median(full[-1]) > 1.5 * median(full[1]):
    failures.append(f"latency grew: {median(full[-1]):.2f} ms in the last minute against "
                    f"{median(full[1]):.2f} ms in the second")
print("soak: " + ("FAILED: " + "; ".join(failures) if failures else "passed"))
sys.exit(1 if failures else 0)
PY
