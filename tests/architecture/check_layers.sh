#!/usr/bin/env bash
# Fails when a library module depends upward: every walkvio::<module> named in
# src/walkvio/<module>/CMakeLists.txt (walkvio_add_library PUBLIC_DEPS / PRIVATE_DEPS,
# target_link_libraries) and every #include "walkvio/<module>/..." in the module's sources must
# be the module itself or one of its allowed dependencies below (the graph of docs/layers.md).
# Also checks that each allowed dependency comes before the module in the root CMakeLists.txt's
# WALKVIO_MODULES (the order the folders are added in).
#
# Usage: check_layers.sh [repository root]   (default: the root this script lives in)
set -euo pipefail

root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}

# module -> the modules it may depend on (directly); keep equal to docs/layers.md.
declare -A allowed=(
  [core]=""
  [io]="core"
  [imu]="core"
  [vision]="core"
  [legs]="core"
  [estimator]="core imu vision legs"
  [odometry]="core io imu vision legs estimator"
  [sim]="core io vision legs"
  [eval]="core"
  [bench]="core io estimator odometry eval"
  [ros]="core io imu vision legs estimator odometry"
)

failures=0
fail() {
  echo "check_layers: $*" >&2
  failures=$((failures + 1))
}

may_use() {  # may_use <module> <dependency>
  local module=$1 dep=$2 a
  [[ $dep == "$module" ]] && return 0
  for a in ${allowed[$module]}; do
    [[ $a == "$dep" ]] && return 0
  done
  return 1
}

# The module order of the root CMakeLists.txt.
order_line=$(grep -E '^\s*set\(WALKVIO_MODULES ' "$root/CMakeLists.txt" || true)
if [[ -z $order_line ]]; then
  fail "$root/CMakeLists.txt: no set(WALKVIO_MODULES ...)"
  order=()
else
  read -r -a order <<<"$(sed -E 's/^\s*set\(WALKVIO_MODULES ([^)]*)\).*/\1/' <<<"$order_line")"
fi
declare -A position=()
for i in "${!order[@]}"; do position[${order[$i]}]=$i; done

for dir in "$root"/src/walkvio/*/; do
  module=$(basename "$dir")
  if [[ ! -v "allowed[$module]" ]]; then
    fail "src/walkvio/$module: a module without a row in the dependency table"
    continue
  fi
  if [[ ! -v "position[$module]" ]]; then
    fail "src/walkvio/$module: not in WALKVIO_MODULES of the root CMakeLists.txt"
  else
    for dep in ${allowed[$module]}; do
      if [[ ! -v "position[$dep]" ]] || ((position[$dep] > position[$module])); then
        fail "WALKVIO_MODULES: $dep must come before $module"
      fi
    done
  fi

  # CMake: walkvio::<name> anywhere outside comments.
  cmake_file="$dir/CMakeLists.txt"
  if [[ -f $cmake_file ]]; then
    while IFS=: read -r line dep; do
      may_use "$module" "$dep" ||
        fail "src/walkvio/$module/CMakeLists.txt:$line: links walkvio::$dep (allowed: ${allowed[$module]:-nothing})"
    done < <(sed -E 's/#.*//' "$cmake_file" | grep -noE 'walkvio::[a-z_]+' | sed -E 's/:walkvio::/:/')
  fi

  # Sources: #include "walkvio/<name>/..." or <walkvio/<name>/...>.
  while IFS=: read -r file line dep; do
    may_use "$module" "$dep" ||
      fail "${file#"$root"/}:$line: includes walkvio/$dep/ (allowed: ${allowed[$module]:-nothing})"
  done < <(grep -rnoE '^\s*#\s*include\s*["<]walkvio/[a-z_]+/' "$dir" \
             --include='*.hpp' --include='*.cpp' --include='*.h' --include='*.in' |
           sed -E 's/^([^:]*):([0-9]+):.*walkvio\/([a-z_]+)\/$/\1:\2:\3/')
done

if ((failures > 0)); then
  echo "check_layers: $failures upward or unknown dependencies (docs/layers.md)" >&2
  exit 1
fi
echo "check_layers: ${#allowed[@]} modules, every dependency points down"
