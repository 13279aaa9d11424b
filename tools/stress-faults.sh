#!/usr/bin/env bash
# Fault stress: route instances solved under random SIGINT / SIGTERM times and small memory
# limits, counting plans lost (a validated plan was reported on stderr, yet stdout holds no
# plan or the exit code is not 0) and internal errors (the targets are 0 and 0).
#
#   tools/stress-faults.sh [OUT.csv]
#
# SIZES (default "4x4 5x4 8x8", loops x trains, from `dartplan generate --mode route`), RUNS
# per size (default 20), DARTPLAN (default build/dartplan). Each run draws one fault: SIGINT or
# SIGTERM after 0.5-8 s, or --memory-limit 20, 50 or 100 with a 10 s limit. Writes one CSV row
# per run (default bench-results/stress-faults.csv) and prints the counts. Exits 1 if any plan
# was lost or any internal error seen. Needs no ../shared.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/bench-results/stress-faults.csv}"
dartplan="${DARTPLAN:-$root/build/dartplan}"
[ -x "$dartplan" ] || "$root/tools/setup.sh" >/dev/null
runs="${RUNS:-20}"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
RANDOM=${STRESS_SEED:-1}

mkdir -p "$(dirname "$out")"
echo "size,run,fault,exit,plan_reported,plan_printed,lost,internal_error" > "$out"
for size in ${SIZES:-4x4 5x4 8x8}; do
  problem="$dir/route-$size.pddl"
  "$dartplan" generate --mode route --loops "${size%x*}" --trains "${size#*x}" --seed 1 --out "$problem"
  for run in $(seq 1 "$runs"); do
    kind=$(( RANDOM % 3 ))
    set +e
    if [ $kind -lt 2 ]; then
      signal=$([ $kind = 0 ] && echo INT || echo TERM)
      delay=$(awk -v r=$RANDOM 'BEGIN {printf "%.2f", 0.5 + 7.5 * r / 32767}')
      fault="SIG$signal@${delay}s"
      "$dartplan" solve "$root/domains/railway/domain.pddl" "$problem" --time-limit 60 >"$dir/out" 2>"$dir/err" &
      pid=$!
      sleep "$delay"
      kill -s "$signal" "$pid" 2>/dev/null
      wait "$pid"
      code=$?
    else
      mb=$(( (RANDOM % 3 == 0) ? 20 : (RANDOM % 2 == 0 ? 50 : 100) ))
      fault="memory-limit-${mb}MB"
      "$dartplan" solve "$root/domains/railway/domain.pddl" "$problem" --time-limit 10 --memory-limit "$mb" \
        >"$dir/out" 2>"$dir/err"
      code=$?
    fi
    set -e
    reported=$(grep -c 'plan with makespan .*validated' "$dir/err" || true)
    printed=$(grep -c '^[0-9.]*: (' "$dir/out" || true)
    lost=0
    if [ "$reported" -gt 0 ] && { [ "$printed" -eq 0 ] || [ "$code" -ne 0 ]; }; then lost=1; fi
    internal=$(grep -c 'internal error' "$dir/err" || true)
    echo "$size,$run,$fault,$code,$reported,$printed,$lost,$internal" >> "$out"
  done
done
awk -F, 'NR > 1 {n++; lost += $7; internal += ($8 > 0); planned += ($5 > 0)}
  END {printf "stress-faults: %d runs, %d with a plan reported, %d plans lost, %d with an internal error\n", n, planned, lost, internal;
       exit (lost + internal > 0)}' "$out" >&2
