#!/usr/bin/env bash
# The figure scripts of tools/plots, as a user runs them by hand and as the walkvio CLI runs them:
#  1. every script compiles (py_compile) and answers --help without matplotlib;
#  2. `walkvio eval --plots` with no usable interpreter, or no script below the data dir, writes
#     plot_data.json, warns with the command to run by hand and still exits 0;
#  3. with matplotlib (else exit 77, skipped): `walkvio eval --plots` draws its two PNGs, and
#     plot_eval.py and plot_bench.py run by hand on small inputs made here draw theirs.
set -u
bin="$1"
src="$2"
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

scripts=("$src"/tools/plots/*.py)
PYTHONPYCACHEPREFIX="$tmp/pycache" "$py" -m py_compile "${scripts[@]}" || bad "py_compile"
for s in "${scripts[@]}"; do
  "$py" "$s" --help >"$tmp/help" 2>&1 && grep -q "usage:" "$tmp/help" || bad "$s --help"
done

# A 40 s circle (radius 2 m) as ground truth and a slightly scaled, offset copy as the estimate.
"$py" - "$tmp" <<'PY'
import math, sys
with open(sys.argv[1] + "/gt.tum", "w") as gt, open(sys.argv[1] + "/est.tum", "w") as est:
    for k in range(400):
        t = 0.1 * k
        a = 2.0 * math.pi * t / 40.0
        x, y = 2.0 * math.cos(a), 2.0 * math.sin(a)
        qz, qw = math.sin(a / 2.0), math.cos(a / 2.0)
        gt.write("%.3f %.6f %.6f 0 0 0 %.6f %.6f\n" % (t, x, y, qz, qw))
        est.write("%.3f %.6f %.6f 0.01 0 0 %.6f %.6f\n" % (t, 1.01 * x + 0.3, y - 0.2, qz, qw))
PY

WALKVIO_PYTHON="$tmp/no_python" "$bin" eval --gt "$tmp/gt.tum" --est "$tmp/est.tum" \
  --plots "$tmp/no_python_plots" >"$tmp/stdout1" 2>"$tmp/stderr1"
code=$?
[ "$code" -eq 0 ] || bad "eval --plots without an interpreter exited $code"
[ -s "$tmp/no_python_plots/plot_data.json" ] || bad "plot_data.json not written without an interpreter"
grep -q "to draw the figures run: .*tools/plots/plot_eval.py.*plot_data.json" "$tmp/stderr1" ||
  bad "no command to run by hand in: $(cat "$tmp/stderr1")"
WALKVIO_DATA_DIR="$tmp" "$bin" eval --gt "$tmp/gt.tum" --est "$tmp/est.tum" \
  --plots "$tmp/no_script_plots" >"$tmp/stdout2" 2>"$tmp/stderr2"
code=$?
[ "$code" -eq 0 ] || bad "eval --plots without the script exited $code"
grep -q "plot_eval.py not found" "$tmp/stderr2" || bad "missing script not named: $(cat "$tmp/stderr2")"

if ! "$py" -c "import matplotlib" 2>/dev/null; then
  echo "SKIP: $py has no matplotlib (scripts/install-deps.sh); the figures were not drawn"
  [ "$fail" -eq 0 ] || exit 1
  exit 77
fi

"$bin" eval --gt "$tmp/gt.tum" --est "$tmp/est.tum" --label est --plots "$tmp/eval" \
  >"$tmp/stdout3" 2>"$tmp/stderr3" || { bad "eval --plots failed"; cat "$tmp/stderr3"; }
for f in trajectories_top.png relative_errors.png plot_data.json; do
  [ -s "$tmp/eval/$f" ] || bad "eval --plots: $f missing"
done
"$py" "$src/tools/plots/plot_eval.py" "$tmp/eval/plot_data.json" "$tmp/eval_by_hand" >/dev/null ||
  bad "plot_eval.py by hand failed"
for f in trajectories_top.png relative_errors.png; do
  [ -s "$tmp/eval_by_hand/$f" ] || bad "plot_eval.py by hand: $f missing"
done

# The bench's plot_data.json in the form src/walkvio/bench/figures.cpp writes, for one sequence.
"$py" - "$tmp/bench_plot_data.json" <<'PY'
import json, math, sys
xs = [2.0 * math.cos(0.05 * k) for k in range(200)]
ys = [2.0 * math.sin(0.05 * k) for k in range(200)]
seq = {"name": "circle_small", "seed": 1, "gt": {"x": xs, "y": ys},
       "top": [{"mode": "walk-vio", "x": [x + 0.01 for x in xs], "y": ys, "rmse_m": 0.01}],
       "relative": [{"mode": "walk-vio", "distances_m": [1.0, 2.0],
                     "trans_m": [[0.01, 0.02, 0.015], [0.02, 0.03, 0.025]]}]}
gamma = [{"path": "circle", "motion": "small", "seed": 1, "t_s": [0.0, 0.1, 0.2],
          "eigenvalues": [[1.0, 0.5, 0.2], [1.0, 0.6, 0.3], [0.9, 0.5, 0.2]]}]
json.dump({"modes": ["walk-vio"], "sequences": [seq], "gamma": gamma}, open(sys.argv[1], "w"))
PY
"$py" "$src/tools/plots/plot_bench.py" "$tmp/bench_plot_data.json" "$tmp/bench_figures" >/dev/null ||
  bad "plot_bench.py failed"
for f in top_circle_small.png relerr_circle_small.png top_all.png gamma_eigenvalues.png; do
  [ -s "$tmp/bench_figures/$f" ] || bad "plot_bench.py: $f missing"
done

[ "$fail" -eq 0 ] && echo "plot_scripts: ok"
exit $fail
