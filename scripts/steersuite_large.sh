#!/usr/bin/env bash
# Runs SteerSuite's larger cases (hundreds to a thousand agents) through `tauwalk run` with no
# animation and prints one markdown row per case: actors, arrived, SteerBench means and the wall
# time of the run. Outside the unit tests: a case can take minutes.
#
#   scripts/steersuite_large.sh [TAUWALK] [CASE.xml ...]
#
# TAUWALK defaults to build/release/apps/tauwalk/tauwalk; the cases default to the list below, read
# from $TAUWALK_STEERSUITE_DIR, else ../shared/scenarios/steersuite beside the project
# (scripts/get_steersuite_cases.sh DIR fetches them). `tauwalk bench --steersuite DIR` times the
# same cases (kSteerSuiteLargeCases in apps/tauwalk/commands.h: keep the two lists alike).
set -euo pipefail
root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tauwalk="${1:-$root_dir/build/release/apps/tauwalk/tauwalk}"
shift || true
suite="${TAUWALK_STEERSUITE_DIR:-$root_dir/../shared/scenarios/steersuite}"
if [[ ! -d "$suite" ]]; then
  echo "steersuite_large: no SteerSuite cases at $suite: get them with" \
    "scripts/get_steersuite_cases.sh DIR and set TAUWALK_STEERSUITE_DIR=DIR" >&2
  exit 2
fi
cases=("$@")
if [ ${#cases[@]} -eq 0 ]; then
  cases=(hallway-one-way.xml hallway-two-way.xml bottleneck-evacuation-2.xml
         bottleneck-squeeze.xml office-complex.xml 4-way-oncomming.xml)
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "| case | actors | arrived | obstacle collisions | body overlaps | time s | effort J/kg | composite02 | wall s |"
echo "|---|---|---|---|---|---|---|---|---|"
for c in "${cases[@]}"; do
  start=$(date +%s.%N)
  if ! "$tauwalk" run "$suite/$c" -o "$out/run" --no-animation --quiet 2> "$out/err"; then
    echo "| $c | failed: $(head -c 200 "$out/err" | tr '\n' ' ') |"
    continue
  fi
  end=$(date +%s.%N)
  python3 - "$out/run/metrics.json" "$out/run/trace.json" "$c" "$start" "$end" <<'PY'
import json, sys
metrics, trace, name, start, end = sys.argv[1:6]
m = json.load(open(metrics))["steerbench"]["mean"]
actors = json.load(open(trace))["actors"]
arrived = sum(1 for a in actors if a["reached_goal"])
print("| %s | %d | %d | %.2f | %.2f | %.1f | %.1f | %.1f | %.1f |" % (
    name, len(actors), arrived, m["obstacle_collisions"], m["actor_collisions"], m["time_s"],
    m["effort_j_per_kg"], m["composite02"], float(end) - float(start)))
PY
done
