#!/usr/bin/env bash
# Runs the same scenes with two tauwalk binaries and compares every output file byte for byte:
# the check that a restructuring changed no behaviour.
#
#   scripts/compare_outputs.sh OLD_TAUWALK NEW_TAUWALK [WORK_DIR]
#
# The scenes: every good scene in scenes/ (and scenes/steersuite/), the built-in street at 60 and
# 24 fps, SteerSuite's cases of up to 20 agents that the test suite runs (from
# $TAUWALK_STEERSUITE_DIR, else ../shared/scenarios/steersuite; skipped, saying so, when neither
# is there) and crowd grids written by NEW_TAUWALK's `tauwalk scene grid-...` (the grids of the
# determinism test and the bench, on 1 and 3 threads). Prints one line per run and a summary;
# exits 1 when any file differs or is missing on one side.
set -euo pipefail

if (($# < 2)); then
  echo "usage: $0 OLD_TAUWALK NEW_TAUWALK [WORK_DIR]" >&2
  exit 2
fi
old=$(realpath "$1")
new=$(realpath "$2")
root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work=${3:-$(mktemp -d)}
mkdir -p "$work"
steersuite=${TAUWALK_STEERSUITE_DIR:-$root_dir/../shared/scenarios/steersuite}

runs=0
differing=0
files=0
# compare NAME [run arguments...]
compare() {
  local name=$1
  shift
  rm -rf "$work/old/$name" "$work/new/$name"
  mkdir -p "$work/old" "$work/new"
  local old_rc=0 new_rc=0
  "$old" run "$@" -o "$work/old/$name" --quiet >"$work/old/$name.log" 2>&1 || old_rc=$?
  "$new" run "$@" -o "$work/new/$name" --quiet >"$work/new/$name.log" 2>&1 || new_rc=$?
  runs=$((runs + 1))
  if ((old_rc != new_rc)); then
    echo "DIFFER $name: exit $old_rc before, $new_rc after"
    differing=$((differing + 1))
    return
  fi
  if [[ ! -d "$work/old/$name" ]]; then
    echo "same   $name: no output (exit $old_rc)"
    return
  fi
  local count
  count=$(find "$work/old/$name" -type f | wc -l)
  files=$((files + count))
  if diff -rq "$work/old/$name" "$work/new/$name" >"$work/$name.diff"; then
    echo "same   $name: $count files"
  else
    echo "DIFFER $name:"
    sed 's/^/         /' "$work/$name.diff"
    differing=$((differing + 1))
  fi
}

for scene in "$root_dir"/scenes/*.json "$root_dir"/scenes/steersuite/*.xml; do
  base=$(basename "$scene")
  [[ $base == bad_* ]] && continue
  compare "scene-${base%.*}" "$scene"
done
compare street
compare street-24fps --fps 24
compare street-3threads --threads 3

if [[ -d $steersuite ]]; then
  suite_cases=$(sed -n '/INSTANTIATE_TEST_SUITE_P/,/);/p' \
    "$root_dir/tests/scenarios/steersuite_suite_test.cc" | grep -o '"[^"]*\.xml"' | tr -d '"')
  for case in $suite_cases; do
    compare "steersuite-${case//\//-}" "$steersuite/$case" --no-animation
  done
  # A few with every export too.
  for case in circle-20.xml frogger.xml doorway-two-way.xml; do
    compare "steersuite-animated-${case%.xml}" "$steersuite/$case"
  done
else
  echo "skipped SteerSuite's cases: no $steersuite (set TAUWALK_STEERSUITE_DIR)"
fi

for grid in grid-200-20-10-w50 grid-60-10-20-w20-s3 grid-1000-100-w100; do
  "$new" scene "$grid" >"$work/$grid.json"
  animate=(--animate 0-9)
  compare "$grid" "$work/$grid.json" "${animate[@]}"
  compare "$grid-3threads" "$work/$grid.json" "${animate[@]}" --threads 3
done

echo "compared $runs runs ($files files before): $differing differ"
((differing == 0))
