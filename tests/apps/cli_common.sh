# Shared set-up of the CLI fault tests (sourced by cli_faults.sh and cli_recovery.sh after
# `bin="$1"`): a scratch folder removed on exit, a failure counter, and helpers.
#   fail MSG            counts a failure and prints it
#   ate EVAL_JSON       the ATE RMSE [m] of a `walkvio eval --json` file
#   below A B           exit 0 if A < B (floats)
#   edit FILE OP ARGS   cli_faults_edit.py on FILE (unlinks before writing: hard-linked copies are safe)
# $det is config/bench_deterministic.yaml: ATE-bounded runs take it (the defaults with the solver
# bound by its iteration count only), since the 40 ms wall-time budget stops solves early on a
# slow machine (or in a sanitizer build) and gives another trajectory.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
det="$here/../../config/bench_deterministic.yaml"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ate() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['ate_rmse_m'])" "$1"; }
below() { /usr/bin/python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < float(sys.argv[2]) else 1)" "$1" "$2"; }
edit() { /usr/bin/python3 "$here/cli_faults_edit.py" "$@" || { echo "edit $* failed"; exit 1; }; }
