#!/usr/bin/env bash
# Unsolvability benchmark: head-on deadlocks from `dartplan generate --mode route --infeasible
# deadlock` (two broad-gauge trains facing each other, every siding meter only, slowdowns and a
# blocked track on top) and their feasible twins (--feasible-twin: one siding dual gauge).
#
#   tools/bench-proofs.sh [OUT.csv]
#
# SIZES (default "2x2 4x2 4x4 6x4 8x6 10x8 12x8", loops x trains), SEEDS (default "1 2 3"),
# TIME_LIMIT (default 60). One CSV row per run in OUT (default bench-results/proofs.csv): exit
# code, status, wall time, what found the plan (the search, LNS with Z3, the horizon loop), the
# states of the projection that proves no plan, the certificate's size, `dartplan check-proof`'s
# exit code (0: it proves the task unsolvable) and time, the explanation and the cause (the
# missing facts in railway words).
# Then per kind and size the median wall time and how many runs were proven unsolvable (the
# deadlocks must all be, each twin never). Needs no ../shared.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/bench-results/proofs.csv}"
limit="${TIME_LIMIT:-60}"
binary="${DARTPLAN:-$root/build/dartplan}"
[ -x "$binary" ] || "$root/tools/setup.sh" >/dev/null
median() { sort -g | awk '{v[NR] = $1} END {if (NR == 0) print "-"; else print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

mkdir -p "$(dirname "$out")"
echo "kind,loops,trains,seed,exit,status,wall_s,found_by,proof_states,certificate_bytes,check_exit,check_s,explanation,cause" > "$out"
for size in ${SIZES:-2x2 4x2 4x4 6x4 8x6 10x8 12x8}; do
  loops=${size%x*}
  trains=${size#*x}
  for seed in ${SEEDS:-1 2 3}; do
    for kind in deadlock twin; do
      problem="$dir/$kind-$size-$seed.pddl"
      twin=()
      [ "$kind" = twin ] && twin=(--feasible-twin)
      "$binary" generate --mode route --loops "$loops" --trains "$trains" --stops 1 --seed "$seed" --slowdowns 3 \
        --blocked-tracks 1 --infeasible deadlock "${twin[@]}" --out "$problem" 2>/dev/null
      start=$(date +%s%N)
      set +e
      rm -f "$dir/cert"
      "$binary" solve "$root/domains/railway/domain.pddl" "$problem" --time-limit "$limit" --json --proof "$dir/cert" >"$dir/json" 2>"$dir/log"
      code=$?
      set -e
      wall=$(awk -v ns="$(( $(date +%s%N) - start ))" 'BEGIN {printf "%.3f", ns / 1e9}')
      case $code in 0) status=plan ;; 3) status=unsolvable ;; 4) status=no-plan ;; *) status=error ;; esac
      explanation=$(grep -m1 '^unsolvable: ' "$dir/log" | sed -e 's/^unsolvable: //' -e 's/"/'"'"'/g' || true)
      cause=$(grep -m1 '^cause: ' "$dir/log" | sed -e 's/^cause: //' -e 's/"/'"'"'/g' || true)
      states=$(sed -n 's/.*(\([0-9]*\) states of.*/\1/p' <<<"$explanation")
      found_by=$(grep -m1 '"found_by":' "$dir/json" | sed -e 's/.*": //' -e 's/[",]//g' -e 's/null//' | tr ' ' '-' || true)
      # A plan from the horizon loop has no found_by: the solver found it.
      [ "$status" = plan ] && [ -z "$found_by" ] && found_by=solver
      bytes= check= check_wall=
      if [ -f "$dir/cert" ]; then
        bytes=$(wc -c < "$dir/cert")
        check_start=$(date +%s%N)
        set +e
        "$binary" check-proof "$root/domains/railway/domain.pddl" "$problem" "$dir/cert" >/dev/null 2>&1
        check=$?
        set -e
        check_wall=$(awk -v ns="$(( $(date +%s%N) - check_start ))" 'BEGIN {printf "%.3f", ns / 1e9}')
      fi
      echo "$kind,$loops,$trains,$seed,$code,$status,$wall,${found_by:-},${states:-},$bytes,$check,$check_wall,\"$explanation\",\"$cause\"" >> "$out"
    done
  done
done

echo "kind size runs proven_unsolvable certified planned median_wall_s"
awk -F, 'NR > 1 {
  key = $1 " " $2 "x" $3
  runs[key]++
  if ($6 == "unsolvable") proven[key]++
  if ($6 == "unsolvable" && $11 == "0") certified[key]++
  if ($6 == "plan") planned[key]++
  print key, $7 > "/dev/stderr"
} END { for (k in runs) print k, runs[k], proven[k] + 0, certified[k] + 0, planned[k] + 0 }' "$out" 2>"$dir/walls" | sort -k1,1 -k2,2V |
  while read -r kind size runs proven certified planned; do
    echo "$kind $size $runs $proven $certified $planned $(awk -v k="$kind $size" '$1 " " $2 == k {print $3}' "$dir/walls" | median)"
  done
echo "wrote $out" >&2
