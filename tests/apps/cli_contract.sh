#!/usr/bin/env bash
# walkvio --help and every subcommand's --help exit 0 and print usage; a wrong flag prints the usage
# and exits 2; no subcommand exits 2.
set -u
bin="$1"
fail=0
check() {  # check <expected exit code> <grep pattern> <args...>
  local expected="$1" pattern="$2"; shift 2
  local out code
  out=$("$bin" "$@" 2>&1); code=$?
  if [ "$code" -ne "$expected" ]; then
    echo "FAIL: walkvio $* exited $code, expected $expected"; echo "$out" | head -5; fail=1
  elif ! grep -q -- "$pattern" <<<"$out"; then
    echo "FAIL: walkvio $* printed no '$pattern'"; echo "$out" | head -5; fail=1
  else
    echo "ok: walkvio $* -> $code"
  fi
}
check 0 "Usage" --help
check 0 "walkvio" --version
check 2 "Usage" --no-such-flag
check 2 "Usage"
subcommands=$("$bin" --help | awk '/^Subcommands:/{on=1; next} on && NF {print $1}')
[ -n "$subcommands" ] || { echo "FAIL: no subcommands listed"; fail=1; }
for sub in $subcommands; do
  check 0 "Usage" "$sub" --help
  check 2 "Usage" "$sub" --no-such-flag
done
check 2 "Usage" eval --gt x --est y --align bogus
exit $fail
