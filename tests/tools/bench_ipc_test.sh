#!/usr/bin/env bash
# The IPC coverage runner on a tiny suite in the IPC layout: a domain with one domain.pddl and
# timed literals, one with a domain file per instance (openstacks' layout), one with a construct
# the planner refuses. Every plan is validated; a refusal is a row with its reason; a second run
# is resumed; another planner's log (POPF's format) is read through --solver.
# Usage: bench_ipc_test.sh DARTPLAN (CTest passes the binary it built).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
[ $# -eq 1 ] && [ -x "$1" ] || { echo "usage: $0 PATH-TO-DARTPLAN" >&2; exit 2; }
export DARTPLAN="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
suite="$work/ipc"
mkdir -p "$suite/window/instances" "$suite/per-instance/domains" "$suite/per-instance/instances" "$suite/tank/instances"
cp "$root/tests/fixtures/solve/window-domain.pddl" "$suite/window/domain.pddl"
cp "$root/tests/fixtures/solve/window-problem.pddl" "$suite/window/instances/instance-1.pddl"
echo "(define (problem p2) (:domain window) (:init (open) (at 2 (not (open)))) (:goal (shipped)))" > "$suite/window/instances/instance-2.pddl"
for k in 1 2; do
  cat > "$suite/per-instance/domains/domain-$k.pddl" <<PDDL
(define (domain step$k) (:requirements :durative-actions)
  (:predicates (done))
  (:durative-action work :parameters () :duration (= ?duration $k) :condition () :effect (at end (done))))
PDDL
  echo "(define (problem q$k) (:domain step$k) (:init) (:goal (done)))" > "$suite/per-instance/instances/instance-$k.pddl"
done
cat > "$suite/tank/domain.pddl" <<'PDDL'
(define (domain tank) (:requirements :durative-actions :numeric-fluents :duration-inequalities)
  (:predicates (full))
  (:functions (level))
  (:durative-action fill :parameters () :duration (at end (<= ?duration (level))) :condition ()
    :effect (and (at end (increase (level) 5)) (at end (full)))))
PDDL
echo "(define (problem t1) (:domain tank) (:init (= (level) 1)) (:goal (full)))" > "$suite/tank/instances/instance-1.pddl"

"$root/tools/bench-ipc" "$suite" --out "$work/ipc.csv" --instances 3 --time-limit 10 -j 2 2> "$work/log" ||
  { cat "$work/log"; exit 1; }
python3 - "$work/ipc.csv" <<'PY'
import csv, sys
rows = {(r["domain"], r["instance"]): r for r in csv.DictReader(open(sys.argv[1]))}
assert len(rows) == 5, sorted(rows)
def check(key, outcome, makespan=""):
    row = rows[key]
    assert row["outcome"] == outcome, row
    assert row["makespan"] == makespan, row
check(("window", "1"), "plan", "13.001")
check(("per-instance", "1"), "plan", "1.000")
check(("per-instance", "2"), "plan", "2.000")
for key in [("window", "1"), ("per-instance", "1"), ("per-instance", "2")]:
    assert rows[key]["valid"] == "yes", rows[key]
# The window closes at 2 before a ship of 3 fits: no plan, whatever the reason.
assert rows[("window", "2")]["outcome"] in ("no-plan", "unsolvable"), rows[("window", "2")]
tank = rows[("tank", "1")]
assert tank["outcome"] == "input-error" and "duration" in tank["reason"], tank
PY
grep -q "dartplan: 3/5 with a valid plan" "$work/log" || { echo "no summary"; cat "$work/log"; exit 1; }
# Resumed: nothing left to run, the same summary.
"$root/tools/bench-ipc" "$suite" --out "$work/ipc.csv" --instances 3 2> "$work/again"
! grep -q "^\[" "$work/again" || { echo "not resumed"; cat "$work/again"; exit 1; }

# Another planner through --solver: its log's last plan is validated (a fake POPF that prints
# one wrong and then, after its search chatter, one right plan for instance 1 of `window`).
cat > "$work/fake-popf" <<'SH'
#!/bin/sh
echo "; Plan found with metric 4.000"
echo "0.000: (ship)  [3.000]"
echo "b (13.001 | 10.001)"
echo "; Plan found with metric 13.001"
echo "10.001: (ship)  [3.000]"
SH
chmod +x "$work/fake-popf"
"$root/tools/bench-ipc" "$suite" --only window --instances 1 --out "$work/ipc.csv" \
  --solver "$work/fake-popf {domain} {problem}" --name popf 2> "$work/log2"
python3 - "$work/ipc.csv" <<'PY'
import csv, sys
row = [r for r in csv.DictReader(open(sys.argv[1])) if r["solver"] == "popf"]
assert len(row) == 1 and row[0]["outcome"] == "plan" and row[0]["valid"] == "yes", row
PY
echo "bench-ipc: all checks passed"
