#!/usr/bin/env bash
# Parse-time benchmark on the published railway instances (../shared): the first and last
# instance of every scale group of ten, and the largest (p100, p199, p200). Writes CSV to
# bench-results/parse.csv (or $1) and prints it. Machine: note `nproc` and the CPU with the
# figures you quote.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/bench-results/parse.csv}"
railway="$root/../shared/benchmarks/railway"
[ -d "$railway" ] || { echo "bench-parse: $railway is absent; nothing to measure" >&2; exit 0; }
[ -x "$root/build/tools/parse_bench/parse_bench" ] || "$root/tools/setup.sh" >/dev/null

problems=()
for n in $(seq 1 10 91) $(seq 10 10 100); do problems+=("$railway/nominal/p$n.pddl"); done
for n in $(seq 101 10 191) $(seq 110 10 200) 199; do problems+=("$railway/disrupted/p$n.pddl"); done
mkdir -p "$(dirname "$out")"
"$root/build/tools/parse_bench/parse_bench" "${RUNS:-15}" "$root/domains/railway/domain.pddl" "${problems[@]}" > "$out"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)" >&2
cat "$out"
