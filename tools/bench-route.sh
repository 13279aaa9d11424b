#!/usr/bin/env bash
# Route-mode benchmark: hand-built instances (tools/route-instance.sh LOOPS TRAINS) of trains in
# both directions through passing loops, each stopping at two. Runs `dartplan solve --json` with
# TIME_LIMIT seconds (default 60) for each size in SIZES (default "2x2 3x3 4x4 6x6 8x8", loops x
# trains) and each encoding in ENCODINGS (default "causal parallel"); writes CSV to
# bench-results/route.csv (or $1) and prints it as a table. Needs no ../shared.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/bench-results/route.csv}"
limit="${TIME_LIMIT:-60}"
[ -x "$root/build/dartplan" ] || "$root/tools/setup.sh" >/dev/null
json() { grep -m1 "\"$1\":" <<<"$2" | sed -e 's/.*": //' -e 's/[",]//g'; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

mkdir -p "$(dirname "$out")"
echo "loops,trains,encoding,exit,status,makespan,lower_bound,wall_s,horizon,actions,checks,occurrences,bool_vars,int_vars,assertions" > "$out"
for size in ${SIZES:-2x2 3x3 4x4 6x6 8x8}; do
  loops=${size%x*}
  trains=${size#*x}
  "$root/tools/route-instance.sh" "$loops" "$trains" > "$dir/route.pddl"
  for encoding in ${ENCODINGS:-causal parallel}; do
    start=$(date +%s%N)
    set +e
    result=$("$root/build/dartplan" solve "$root/domains/railway/domain.pddl" "$dir/route.pddl" --json -q \
      --time-limit "$limit" --encoding "$encoding" 2>/dev/null)
    code=$?
    set -e
    wall=$(awk -v ns="$(( $(date +%s%N) - start ))" 'BEGIN {printf "%.3f", ns / 1e9}')
    actions=$(grep -c '"action":' <<<"$result" || true)
    echo "$loops,$trains,$encoding,$code,$(json status "$result" | tr ' ' '-'),$(json makespan "$result"),$(json lower_bound "$result"),$wall,$(json horizon "$result"),$actions,$(json checks "$result"),$(json occurrences "$result"),$(json bool_vars "$result"),$(json int_vars "$result"),$(json assertions "$result")" >> "$out"
  done
done
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); limit ${limit}s" >&2
column -s, -t < "$out" >&2
