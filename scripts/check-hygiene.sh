#!/usr/bin/env bash
# Checks that the tree reads as a manual and a reference, not as a development log: no session
# numbers, issue references, references to a design document that is not in the repository,
# temporary paths, commit ids, machine descriptions or "target met" remarks in the README, the
# docs, the sources, the apps, the configs, the scripts, the tests and the ROS files; and that the
# README stays a short manual (at most 12288 bytes).
#
# Usage: bash scripts/check-hygiene.sh [SOURCE_DIR]   (default: the repository holding this script)
# Prints every hit as file:line: text and exits 1 if there is any, 0 otherwise (2 if grep fails).
set -euo pipefail

root="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
cd "$root"

readme_max_bytes=12288
paths=(README.md docs src apps config scripts tests ros)
existing=()
for p in "${paths[@]}"; do
  [[ -e "$p" ]] && existing+=("$p")
done

# name|Perl regex. Each pattern is tuned to history-like text only:
#  - "#N" counts as an issue reference only after a space, "(" or "[" and when the number ends
#    the word (so colours such as "#1f77b4" do not match); the log message "reset #N" is allowed.
#  - a commit id is a free-standing 7-40 character hex word holding both a digit and a letter
#    a-f: not part of a longer word, a number, a path or a colour, so decimal figures, hex
#    constants such as 0x9e3779b97f4a7c15 and mantissas such as 4.76187114e-01 do not match.
#  - a scratch-folder path (/tm[p]/) is allowed as the value of a VINS-Fusion config's output_path
#    (a test input).
patterns=(
  'session number|\b[Ss]ession [0-9]'
  'issue number|\b[Ii]ssues? [0-9]'
  'issue reference|(?<!reset )(?:^|(?<=[\s(\[]))#[0-9]{1,5}(?![0-9A-Za-z_])'
  'reference to an absent design document|\b[Dd]esig[n] (?:sections?\b|[0-9])'
  'scratch-folder path|(?<!output_path: \\")/tm[p]/'
  'commit id|(?<![\w.\-/#])(?=[0-9a-f]*[a-f])(?=[0-9a-f]*[0-9])[0-9a-f]{7,40}(?![\w+\-]|\.\w)'
  'target remark|\btarget (?:met|missed)\b'
  'machine description|\b(?:CI|idle) machine\b'
)

# This script names the patterns it looks for; it is not itself searched.
self="scripts/check-hygiene.sh"

hits=0
for entry in "${patterns[@]}"; do
  name="${entry%%|*}"
  regex="${entry#*|}"
  rc=0
  out=$(grep -rInP --exclude-dir=.git --exclude='*.png' --exclude='*.sha256' \
          -e "$regex" "${existing[@]}") || rc=$?
  if (( rc > 1 )); then
    echo "check-hygiene: grep failed on the pattern '$name' (exit $rc)" >&2
    exit 2
  fi
  while IFS= read -r line; do
    [[ -z "$line" ]] && continue
    file="${line%%:*}"
    [[ "$file" == "$self" ]] && continue
    printf '%s  [%s]\n' "$line" "$name"
    hits=$((hits + 1))
  done <<< "$out"
done

if [[ -f README.md ]]; then
  size=$(wc -c < README.md)
  if (( size > readme_max_bytes )); then
    printf 'README.md: %d bytes, more than %d  [README size]\n' "$size" "$readme_max_bytes"
    hits=$((hits + 1))
  fi
fi

if (( hits > 0 )); then
  printf 'check-hygiene: %d hit(s)\n' "$hits" >&2
  exit 1
fi
echo "check-hygiene: clean"
