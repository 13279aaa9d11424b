#!/usr/bin/env bash
# tools/reproduce.sh [SUITE] [OUT]: the paper's evaluation in one command. Builds (installing what
# is missing), solves every instance of SUITE (default: the published benchmark in ../shared)
# with tools/bench (-j 2, 300 s per instance, resumable), then writes the report with the
# published POPF/OPTIC results beside dartplan's: OUT/report.md and its figures (default
# bench-results/reproduce). About 30 s on the published suite with 2 cores.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
suite="${1:-$root/../shared/benchmarks/railway}"
out="${2:-$root/bench-results/reproduce}"
[ -d "$suite" ] || { echo "reproduce: $suite is absent" >&2; exit 2; }
"$root/tools/setup.sh" > /dev/null
"$root/tools/bench" "$suite" --out "$out/results.csv" -j "${JOBS:-2}" --time-limit "${TIME_LIMIT:-300}"
anchor=()
[ -f "$suite/anchor_results.csv" ] && anchor=(--anchor "$suite/anchor_results.csv")
"$root/tools/report" "$out/results.csv" "${anchor[@]}" --out "$out"
echo "reproduce: $out/report.md" >&2
