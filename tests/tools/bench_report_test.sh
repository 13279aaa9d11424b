#!/usr/bin/env bash
# The benchmark runner and the report on a tiny generated suite (two nominal instances and the
# disrupted twin of one): every CSV column filled, the report and its figures written.
# Usage: bench_report_test.sh DARTPLAN (the binary to test; CTest passes the one it built).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
[ $# -eq 1 ] && [ -x "$1" ] || { echo "usage: $0 PATH-TO-DARTPLAN" >&2; exit 2; }
export DARTPLAN="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/suite/nominal" "$work/suite/disrupted"
gen() { "$DARTPLAN" generate --trains 1 --stations 2 --points 8 --junctions 0 "$@"; }
gen --seed 1 --out "$work/suite/nominal/p1.pddl"
gen --seed 2 --out "$work/suite/nominal/p2.pddl"
gen --seed 1 --blocked-trains 1 --slowdowns 1 --out "$work/suite/disrupted/p101.pddl"

"$root/tools/bench" "$work/suite" --out "$work/run.csv" -j 2 --time-limit 10 2> "$work/bench.log" ||
  { cat "$work/bench.log"; exit 1; }
rows=$(($(wc -l < "$work/run.csv") - 1))
[ "$rows" = 3 ] || { echo "expected 3 rows, got $rows"; cat "$work/run.csv"; exit 1; }
# Every column filled, but the recovery overhead of nominal instances (they have no twin).
python3 - "$work/run.csv" <<'PY'
import csv, sys
for row in csv.DictReader(open(sys.argv[1])):
    empty = [k for k, v in row.items() if v == "" and not (k == "recovery_overhead" and row["kind"] == "nominal")]
    assert not empty, f"{row['instance']}: empty columns {empty}"
    assert row["outcome"] == "plan" and row["valid"] == "yes", row
PY
# Resumable: a second run has nothing to do.
again="$("$root/tools/bench" "$work/suite" --out "$work/run.csv" 2>&1)"
[[ "$again" == *"0 instances to run"* ]] || { echo "not resumed: $again"; exit 1; }

"$root/tools/report" "$work/run.csv" --out "$work/report" 2> "$work/report.log" || { cat "$work/report.log"; exit 1; }
for f in report.md time_vs_scale.png delay_by_scale.png delay_breakdown.png makespan_vs_bound.png; do
  [ -s "$work/report/$f" ] || { echo "missing $f"; ls "$work/report"; exit 1; }
done
grep -q "## Resilience" "$work/report/report.md"
echo "bench and report: ok"
