#!/usr/bin/env bash
# The benchmark runner and the report on a tiny generated suite (two nominal instances and the
# disrupted twin of one): every CSV column filled, a progress line per instance, the same rows
# through GNU parallel and a Slurm array as locally, the report and its captioned figures
# written, and a mixed subset of two planners compared over the instances both attempted,
# under the smaller limit, with twins paired.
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

grep -q "\[3/3 done, 3 solved, " "$work/bench.log" || { echo "no progress line"; cat "$work/bench.log"; exit 1; }

# The same suite through GNU parallel and through a Slurm array's task body, merged: the same
# rows as the local run (times aside).
same_rows() {
  python3 - "$1" "$2" <<'PY'
import csv, sys
def rows(path):
    keep = ("instance", "kind", "solver", "time_limit_s", "outcome", "makespan", "plan_length", "valid",
            "total_delay", "recovery_overhead")
    return sorted(tuple(r[k] for k in keep) for r in csv.DictReader(open(path)))
assert rows(sys.argv[1]) == rows(sys.argv[2]), (rows(sys.argv[1]), rows(sys.argv[2]))
PY
}
"$root/tools/bench" "$work/suite" --out "$work/gnu.csv" --time-limit 10 --emit parallel 2>/dev/null
parallel -j 2 < "$work/gnu/bench.parallel" > /dev/null 2>&1
"$root/tools/bench" --merge "$work/gnu/parts" --out "$work/gnu.csv" 2>/dev/null
same_rows "$work/run.csv" "$work/gnu.csv"
[ -s "$work/gnu/plans/p101.plan" ] || { echo "merge left the plans behind"; exit 1; }
"$root/tools/bench" "$work/suite" --out "$work/slurm.csv" --time-limit 10 --emit slurm 2>/dev/null
bash -n "$work/slurm/bench.slurm"
grep -q "^#SBATCH --array=0-2$" "$work/slurm/bench.slurm"
# The array's tasks one at a time, the merge after the first and again at the end (resumable).
SLURM_ARRAY_TASK_ID=0 bash "$work/slurm/bench.slurm" > /dev/null 2>&1
"$root/tools/bench" --merge "$work/slurm/parts" --out "$work/slurm.csv" 2>/dev/null
for task in 1 2; do SLURM_ARRAY_TASK_ID=$task bash "$work/slurm/bench.slurm" > /dev/null 2>&1; done
"$root/tools/bench" --merge "$work/slurm/parts" --out "$work/slurm.csv" 2>/dev/null
same_rows "$work/run.csv" "$work/slurm.csv"

"$root/tools/report" "$work/run.csv" --out "$work/report" 2> "$work/report.log" || { cat "$work/report.log"; exit 1; }
for f in report.md time_vs_scale.png delay_by_scale.png delay_breakdown.png makespan_vs_bound.png; do
  [ -s "$work/report/$f" ] || { echo "missing $f"; ls "$work/report"; exit 1; }
done
grep -q "## Resilience" "$work/report/report.md"
[ "$(grep -c '^\*Figure [0-9]\.' "$work/report/report.md")" = 4 ] || { echo "a figure without its caption"; exit 1; }

# A mixed subset: a second planner that attempted only p1 and p101, under a 5 s limit, and
# took 7 s on p101. Compared over the common set (p1, p101), under 5 s (p101 unsolved for
# it), with the limit in the headers; resilience pairs p101 with p1.
python3 - "$work/run.csv" "$work/other.csv" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["instance"] in ("p1", "p101")]
with open(sys.argv[2], "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=rows[0].keys())
    w.writeheader()
    for r in rows:
        w.writerow(dict(r, solver="other", time_limit_s="5", wall_s="7.000" if r["instance"] == "p101" else "0.500"))
PY
"$root/tools/report" "$work/run.csv" "$work/other.csv" --out "$work/mixed" 2> "$work/report.log" || { cat "$work/report.log"; exit 1; }
python3 - "$work/run.csv" "$work/mixed/report.md" <<'PY'
import csv, sys
rows = {r["instance"]: r for r in csv.DictReader(open(sys.argv[1]))}
md = open(sys.argv[2]).read()
def check(what, ok):
    assert ok, f"{what}\n{md}"
check("the common set", "the 2 instances every solver attempted (dartplan also attempted 1 others, left out)" in md)
check("the comparison limit", "IPC agile score (limit 5 s)" in md and "limit 300" not in md)
check("common-set coverage", "| dartplan | 2/2 |" in md and "| other | 1/2 |" in md)
check("group table over the common set", "| nominal | S1 | 1/1," in md)
inflation = float(rows["p101"]["makespan"]) / float(rows["p1"]["makespan"])
check(f"resilience pairs p101 with p1 (inflation {inflation:.2f})", f"| S1 | 1 | {inflation:.2f} |" in md)
PY
echo "bench and report: ok"
