#!/usr/bin/env bash
# Grounding benchmark on the 200 published railway instances (../shared): runs
# `dartplan ground --stats` RUNS times per instance (default 3) and keeps the median wall time.
# Writes CSV to bench-results/ground.csv (or $1), then prints medians per scale group.
# DOMAIN=path overrides the domain (default: the project's domains/railway/domain.pddl);
# SUITE=dir another suite of the same layout (`dartplan generate --suite paper --out dir`, whose
# VL instances are the large ones), ONLY="91 191" some instances, DARTPLAN=binary a baseline.
set -euo pipefail
name=bench-ground
source "$(dirname "${BASH_SOURCE[0]}")/bench-common.sh"
out="${1:-$root/bench-results/ground.csv}"
runs="${RUNS:-3}"
field() { awk -v label="$1" -v col="$2" 'index($0, label) == 1 { gsub(/[()]/, " "); print $col; exit }'; }

mkdir -p "$(dirname "$out")"
echo "instance,kind,group,atoms,reachable_atoms,ground_actions,happenings,reachability_s,grounding_s,peak_mb,wall_s" > "$out"
for n in ${ONLY:-$(seq 1 200)}; do
  kind=$(kind_of "$n")
  group=$(group_of "$n")
  problem="$railway/$kind/p$n.pddl"
  walls=()
  for _ in $(seq 1 "$runs"); do
    start=$(date +%s%N)
    stats=$("${DARTPLAN:-$root/build/dartplan}" ground "$domain" "$problem" --stats)
    walls+=("$(( $(date +%s%N) - start ))")
  done
  wall=$(printf '%s\n' "${walls[@]}" | median | awk '{printf "%.4f", $1 / 1e9}')
  atoms=$(field "atoms" 2 <<<"$stats")
  reachable=$(field "atoms" 3 <<<"$stats")
  actions=$(field "ground actions" 3 <<<"$stats")
  happenings=$(field "happenings" 2 <<<"$stats")
  reach=$(field "  reachability" 2 <<<"$stats")
  total=$(field "  total" 2 <<<"$stats")
  peak=$(field "  total" 4 <<<"$stats")
  grounding=$(awk -v t="$total" -v p="$(field "  parse" 2 <<<"$stats")" 'BEGIN {printf "%.4f", t - p}')
  echo "p$n,$kind,$group,$atoms,$reachable,$actions,$happenings,$reach,$grounding,$peak,$wall" >> "$out"
done

echo "$(machine); domain $domain" >&2
printf '%-10s %-4s %10s %10s %12s %12s %10s\n' kind group actions atoms grounding_s wall_s peak_mb
for kind in nominal disrupted; do
  for group in "${groups[@]}"; do
    rows=$(awk -F, -v k="$kind" -v g="$group" '$2 == k && $3 == g' "$out")
    col() { cut -d, -f"$1" <<<"$rows" | median; }
    printf '%-10s %-4s %10s %10s %12s %12s %10s\n' "$kind" "$group" "$(col 6)" "$(col 4)" "$(col 9)" "$(col 11)" "$(col 10)"
  done
done
