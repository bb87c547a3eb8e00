#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (ASan + UBSan + libFuzzer) in build-fuzz
# (or in WALKVIO_FUZZ_BUILD, used as it is when already configured for fuzzing) and runs each
# for the given time, two at a time, starting from its seed corpus tests/fuzz/corpus/<target>/
# (the inputs found are kept in <build>/corpus/<target>/).
# Fails on any crash, leak, timeout or out-of-memory input and prints the reproducer's path.
# Usage: bash scripts/fuzz.sh [seconds-per-target] [target ...]   (default 60 s, every target)
# WALKVIO_FUZZ_RUNS=N replaces the time budget by N inputs per target from the fixed seed
# WALKVIO_FUZZ_SEED (default 1): the same inputs on every machine, as CI needs (scripts/test.sh).
set -uo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
build="${WALKVIO_FUZZ_BUILD:-build-fuzz}"
jobs="$(nproc 2>/dev/null || echo 2)"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=($(sed -n 's/^walkvio_add_fuzzer(\(fuzz_[a-z0-9_]*\).*/\1/p' tests/fuzz/CMakeLists.txt))
fi

start=$(date +%s)
mkdir -p "$build"
# A tree configured with WALKVIO_FUZZ (scripts/test.sh's build-ci) is used as it is.
if ! grep -q "^WALKVIO_FUZZ:BOOL=ON" "$build/CMakeCache.txt" 2>/dev/null; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld \
    -DWALKVIO_FUZZ=ON -DWALKVIO_BUILD_TESTS=OFF -DWALKVIO_BUILD_BENCH=OFF > "$build/configure.log" 2>&1 \
    || { cat "$build/configure.log"; echo "fuzz: configure failed"; exit 1; }
fi
cmake --build "$build" -j "$jobs" --target "${targets[@]}" || { echo "fuzz: build failed"; exit 1; }
runs="${WALKVIO_FUZZ_RUNS:-}"
if [ -n "$runs" ]; then
  budget="-runs=$runs -seed=${WALKVIO_FUZZ_SEED:-1}"
  echo "fuzz: built ${#targets[@]} targets in $(( $(date +%s) - start )) s; $runs inputs each, seed ${WALKVIO_FUZZ_SEED:-1}"
else
  budget="-max_total_time=$seconds"
  echo "fuzz: built ${#targets[@]} targets in $(( $(date +%s) - start )) s; ${seconds} s each"
fi

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
run_one() {  # run_one <target>: fuzz it; exit status 0 when nothing was found
  local target="$1" name="${1#fuzz_}"
  local artifacts="$build/artifacts/$name/" corpus="$build/corpus/$name"
  rm -rf "$artifacts"; mkdir -p "$artifacts" "$corpus"
  # shellcheck disable=SC2086  # $budget is two flags
  "$build/tests/fuzz/$target" $budget -timeout=10 -rss_limit_mb=2048 \
    -max_len=4096 -print_final_stats=1 -artifact_prefix="$artifacts" \
    "$corpus" "tests/fuzz/corpus/$name" > "$build/artifacts/$name.log" 2>&1
  local code=$?
  local found
  found=$(ls "$artifacts" 2>/dev/null)
  local execs
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/artifacts/$name.log")
  if [ "$code" -ne 0 ] || [ -n "$found" ]; then
    echo "FAIL $target (exit $code), log $build/artifacts/$name.log"
    grep -m3 -E "ERROR|SUMMARY|property violated|uncaught|terminate" "$build/artifacts/$name.log"
    for f in $found; do echo "  reproducer: $artifacts$f   (rerun: $build/tests/fuzz/$target $artifacts$f)"; done
    return 1
  fi
  echo "ok   $target: ${execs:-?} inputs, corpus $(ls "$corpus" | wc -l) files"
}
export -f run_one
export build budget
status=0
printf '%s\n' "${targets[@]}" | xargs -P 2 -I{} bash -c 'run_one {}' || status=1
echo "fuzz: $([ $status -eq 0 ] && echo "all ${#targets[@]} targets clean" || echo "FOUND PROBLEMS") in $(( $(date +%s) - start )) s"
exit $status
