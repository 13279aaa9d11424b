#!/usr/bin/env bash
# Dispatching benchmark: route instances from `dartplan generate --mode route` (single track,
# passing loops, trains from both ends that must meet and pass) solved with default settings.
#
#   tools/bench-dispatch.sh [OUT.csv]
#
# SIZES (default "3x2 4x4 5x4 6x6 8x8", loops x trains), SEEDS (default "1 2 3"), DISRUPTIONS
# (default none: generate's disruption options, e.g. "--blocked-tracks 1 --slowdowns 1"), TIME_LIMIT
# (default 60), and SOLVERS: space-separated label=binary pairs (default "new=$DARTPLAN" or
# "new=build/dartplan"; add e.g. base=/tmp/dartplan-old to compare with a baseline built on the
# same machine). Writes one CSV row per run to OUT (default bench-results/dispatch.csv), then per
# size the median makespan, lower bound and gap (makespan / lower bound) of each solver and, for
# every solver after the first, the median per-instance ratio of its makespan to the first's.
# Instances are generated with the first solver's binary. Needs no ../shared. SUMMARIZE=1 only
# summarises OUT (CSVs of separate runs concatenated, say), with the first solver in SOLVERS
# (labels only) as the reference.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/bench-results/dispatch.csv}"
limit="${TIME_LIMIT:-60}"
solvers="${SOLVERS:-new=${DARTPLAN:-$root/build/dartplan}}"
[ -x "$root/build/dartplan" ] || [ -n "${DARTPLAN:-}" ] || "$root/tools/setup.sh" >/dev/null
json() { grep -m1 "\"$1\":" <<<"$2" | sed -e 's/.*": //' -e 's/[",]//g'; }
median() { sort -g | awk '{v[NR] = $1} END {if (NR == 0) print "-"; else print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
first_binary="${solvers%% *}"
first_binary="${first_binary#*=}"

if [ -z "${SUMMARIZE:-}" ]; then
mkdir -p "$(dirname "$out")"
echo "solver,loops,trains,seed,exit,status,makespan,lower_bound,wall_s,first_plan_s,actions,found_by" > "$out"
for size in ${SIZES:-3x2 4x4 5x4 6x6 8x8}; do
  loops=${size%x*}
  trains=${size#*x}
  for seed in ${SEEDS:-1 2 3}; do
    problem="$dir/route-$size-$seed.pddl"
    # shellcheck disable=SC2086 # DISRUPTIONS is a list of options
    "$first_binary" generate --mode route --loops "$loops" --trains "$trains" --seed "$seed" ${DISRUPTIONS:-} --out "$problem"
    for pair in $solvers; do
      label=${pair%%=*}
      binary=${pair#*=}
      start=$(date +%s%N)
      set +e
      result=$("$binary" solve "$root/domains/railway/domain.pddl" "$problem" --json --time-limit "$limit" 2>"$dir/log")
      code=$?
      set -e
      wall=$(awk -v ns="$(( $(date +%s%N) - start ))" 'BEGIN {printf "%.3f", ns / 1e9}')
      # The first "plan with makespan" line of the progress log: when a first plan existed.
      first=$(grep -m1 'plan with makespan' "$dir/log" | sed -n 's/^\[t=\([0-9.]*\)s.*/\1/p')
      actions=$(grep -c '"action":' <<<"$result" || true)
      echo "$label,$loops,$trains,$seed,$code,$(json status "$result" | tr ' ' '-'),$(json makespan "$result"),$(json lower_bound "$result"),$wall,${first:-},$actions,$(json found_by "$result" | tr ' ' '-')" >> "$out"
    done
  done
done
fi

# Per size and solver: medians; ratios per instance against the first solver.
{
  echo "size solver runs median_makespan median_lower_bound median_gap median_ratio_to_${solvers%%=*}"
  awk -F, -v first="${solvers%%=*}" '
    NR > 1 {
      key = $2 "x" $3; inst = key "," $4
      if ($7 != "") { ms[$1, inst] = $7; lb[$1, inst] = $8 }
      sizes[key] = 1; labels[$1] = 1; insts[key, $4] = 1
    }
    END {
      for (k in sizes) for (l in labels) for (ki in insts) {
        split(ki, part, SUBSEP); if (part[1] != k) continue
        inst = k "," part[2]
        if (!((l, inst) in ms)) continue
        print k, l, ms[l, inst], lb[l, inst], ms[l, inst] / lb[l, inst], \
          ((first, inst) in ms) ? ms[l, inst] / ms[first, inst] : "-"
      }
    }' "$out" | sort -k1,1V -k2,2 > "$dir/rows"
  for key in $(cut -d' ' -f1,2 "$dir/rows" | sort -u | tr ' ' '/'); do
    size=${key%/*}; label=${key#*/}
    rows=$(awk -v s="$size" -v l="$label" '$1 == s && $2 == l' "$dir/rows")
    col() { awk -v c="$1" '{print $c}' <<<"$rows" | grep -v '^-$' | median; }
    echo "$size $label $(wc -l <<<"$rows") $(col 3) $(col 4) $(col 5) $(col 6)"
  done
} | column -t >&2
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); limit ${limit}s; csv: $out" >&2
