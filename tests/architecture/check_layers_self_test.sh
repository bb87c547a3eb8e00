#!/usr/bin/env bash
# check_layers.sh must fail on an upward dependency: a copy of the module folders with one
# upward link in io's CMakeLists.txt, then with one upward #include in a vision source, then
# with a module missing from the table.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fresh_copy() {
  rm -rf "$tmp/repo"
  mkdir -p "$tmp/repo/src"
  cp "$root/CMakeLists.txt" "$tmp/repo/"
  cp -r "$root/src/walkvio" "$tmp/repo/src/"
}

expect_failure() {  # expect_failure <what> <message the check must print>
  local out
  if out=$(bash "$here/check_layers.sh" "$tmp/repo" 2>&1); then
    echo "self test: check_layers.sh accepted $1" >&2
    exit 1
  fi
  if ! grep -qF -- "$2" <<<"$out"; then
    echo "self test: check_layers.sh failed on $1 without naming it: $out" >&2
    exit 1
  fi
}

fresh_copy
bash "$here/check_layers.sh" "$tmp/repo" >/dev/null

fresh_copy
sed -i 's/PUBLIC_DEPS walkvio::core/PUBLIC_DEPS walkvio::core walkvio::odometry/' \
  "$tmp/repo/src/walkvio/io/CMakeLists.txt"
expect_failure "io linking odometry" "src/walkvio/io/CMakeLists.txt"

fresh_copy
sed -i '1a #include "walkvio/estimator/estimator.hpp"' "$tmp/repo/src/walkvio/vision/camera_model.cpp"
expect_failure "vision including estimator" "src/walkvio/vision/camera_model.cpp:2: includes walkvio/estimator/"

fresh_copy
mkdir -p "$tmp/repo/src/walkvio/extra"
expect_failure "a module outside the table" "src/walkvio/extra"

echo "self test: check_layers.sh rejects upward links, upward includes and unknown modules"
