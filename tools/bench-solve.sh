#!/usr/bin/env bash
# Solving benchmark on the 200 published railway instances (../shared): runs `dartplan solve
# --json` on each with TIME_LIMIT seconds (default 60), ENCODING (default parallel), and writes
# per-instance CSV to bench-results/solve.csv (or $1) with the published POPF and OPTIC
# makespans beside ours, then prints per-group medians. INSTANCES="1 5 101" limits the set;
# SOLVE_ARGS="--no-search" passes more options to `dartplan solve`.
set -euo pipefail
name=bench-solve
source "$(dirname "${BASH_SOURCE[0]}")/bench-common.sh"
out="${1:-$root/bench-results/solve.csv}"
limit="${TIME_LIMIT:-60}"
encoding="${ENCODING:-parallel}"
json() { grep -m1 "\"$1\":" <<<"$2" | sed -e 's/.*": //' -e 's/[",]//g'; }
published() { awk -F, -v i="$1" -v p="$2" '$1 == i && $3 == p {print $10}' "$railway/anchor_results.csv"; }

mkdir -p "$(dirname "$out")"
echo "instance,kind,group,encoding,exit,status,makespan,lower_bound,popf,optic,wall_s,horizon,actions,checks,occurrences,bool_vars,int_vars,assertions" > "$out"
for n in ${INSTANCES:-$(seq 1 200)}; do
  kind=$(kind_of "$n")
  group=$(group_of "$n")
  start=$(date +%s%N)
  set +e
  result=$("$root/build/dartplan" solve "$domain" "$railway/$kind/p$n.pddl" --json -q --time-limit "$limit" --encoding "$encoding" ${SOLVE_ARGS:-} 2>/dev/null)
  code=$?
  set -e
  wall=$(awk -v ns="$(( $(date +%s%N) - start ))" 'BEGIN {printf "%.3f", ns / 1e9}')
  actions=$(grep -c '"action":' <<<"$result" || true)
  echo "p$n,$kind,$group,$encoding,$code,$(json status "$result" | tr ' ' '-'),$(json makespan "$result"),$(json lower_bound "$result"),$(published "p$n" POPF),$(published "p$n" OPTIC),$wall,$(json horizon "$result"),$actions,$(json checks "$result"),$(json occurrences "$result"),$(json bool_vars "$result"),$(json int_vars "$result"),$(json assertions "$result")" >> "$out"
done

echo "$(machine); encoding $encoding, limit ${limit}s${SOLVE_ARGS:+, $SOLVE_ARGS}" >&2
printf '%-10s %-4s %7s %9s %9s %9s %8s\n' kind group solved optimal wall_s max_wall same_as_popf
for kind in nominal disrupted; do
  for group in "${groups[@]}"; do
    rows=$(awk -F, -v k="$kind" -v g="$group" '$2 == k && $3 == g' "$out")
    [ -n "$rows" ] || continue
    solved=$(awk -F, '$5 == 0' <<<"$rows" | wc -l)
    optimal=$(awk -F, '$6 == "optimal"' <<<"$rows" | wc -l)
    same=$(awk -F, '$9 != "" && $7 == sprintf("%.3f", $9)' <<<"$rows" | wc -l)
    printf '%-10s %-4s %7s %9s %9s %9s %8s\n' "$kind" "$group" "$solved/$(wc -l <<<"$rows")" "$optimal" \
      "$(cut -d, -f11 <<<"$rows" | median)" "$(cut -d, -f11 <<<"$rows" | sort -g | tail -1)" "$same"
  done
done
