#!/usr/bin/env bash
# The command line under faults and bad input, through the real binary: each case checks the
# exit code, that a plan is printed (and valid) where one existed, and that no "internal
# error" appears anywhere. Usage: faults_test.sh DARTPLAN (CTest passes the binary it built).
set -uo pipefail
dartplan="${1:?usage: $0 DARTPLAN}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
domain="$root/domains/railway/domain.pddl"
example="$root/problems/railway/example.pddl"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0

fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
# expect NAME CODE: the last command's exit code ($code) and no internal error on its stderr.
expect() {
  [ "$code" = "$2" ] || fail "$1: exit $code, expected $2 ($(tail -c 300 "$dir/err"))"
  if grep -q "internal error" "$dir/err"; then fail "$1: internal error: $(grep -m1 'internal error' "$dir/err")"; fi
}
# printed_plan_valid NAME PROBLEM: stdout holds a plan that validates.
printed_plan_valid() {
  grep -q '^[0-9.]*: (' "$dir/out" || { fail "$1: no plan printed"; return; }
  "$dartplan" validate "$domain" "$2" "$dir/out" > /dev/null 2>&1 || fail "$1: the printed plan does not validate"
}
run() { "$@" > "$dir/out" 2> "$dir/err"; code=$?; }

"$dartplan" generate --mode route --loops 4 --trains 4 --seed 1 --out "$dir/route.pddl" || exit 1
"$dartplan" generate --mode route --loops 8 --trains 8 --seed 1 --out "$dir/route8.pddl" || exit 1

# Signals after a plan exists: SIGTERM (timeout, Slurm) and SIGINT print the best plan, exit 0.
for signal in TERM INT; do
  "$dartplan" solve "$domain" "$dir/route.pddl" --time-limit 60 > "$dir/out" 2> "$dir/err" &
  pid=$!
  sleep 3
  kill -s "$signal" "$pid"
  wait "$pid"
  code=$?
  expect "SIG$signal after a plan" 0
  printed_plan_valid "SIG$signal after a plan" "$dir/route.pddl"
  grep -q "before a plan was found" "$dir/err" && fail "SIG$signal: stderr says no plan was found"
done

# Out of memory after a plan: the plan, best found.
run "$dartplan" solve "$domain" "$dir/route8.pddl" --time-limit 20 --memory-limit 20
expect "memory limit 20 MB after a plan" 0
printed_plan_valid "memory limit 20 MB after a plan" "$dir/route8.pddl"

# A generous memory limit changes nothing: Z3 decides the same (its watermark is in bytes; 4096
# taken as bytes made every check give up at once). The formula alone, no search.
window="$root/tests/fixtures/solve/window"
for limit in "" "--memory-limit 4096" "--memory-limit 8000"; do
  run "$dartplan" solve "$window-domain.pddl" "$window-problem.pddl" --no-search --time-limit 20 $limit
  expect "the formula alone with '$limit'" 0
  grep -q '^10.001: (ship) \[3.000\]' "$dir/out" || fail "the formula alone with '$limit': $(cat "$dir/out") $(tail -c 200 "$dir/err")"
done

# --json answers with an object even when the busy solver is abandoned at the limit, no plan.
run "$dartplan" solve "$domain" "$dir/route8.pddl" --no-search --time-limit 2 --json -q
expect "--json, abandoned without a plan" 4
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["status"] == "no plan" and j["plan"] is None and j["reason"], j' "$dir/out" ||
  fail "--json, abandoned without a plan: $(head -c 300 "$dir/out")"

# The limit holds while the task loads: 24 loops x 128 trains take seconds to parse and ground
# (3.3 s under a 0.3 s limit before the loading was watched too); the answer comes at the limit.
"$dartplan" generate --mode route --loops 24 --trains 128 --seed 1 --out "$dir/route-large.pddl" || exit 1
started=$(date +%s%N)
run "$dartplan" solve "$domain" "$dir/route-large.pddl" --time-limit 0.3
elapsed_ms=$(( ($(date +%s%N) - started) / 1000000 ))
expect "a limit shorter than loading" 4
[ "$elapsed_ms" -lt 1500 ] || fail "a limit shorter than loading: the answer came after $elapsed_ms ms, the limit is 300 ms"

# --out that cannot be written is refused before solving, with the system's reason.
run "$dartplan" solve "$domain" "$example" --out /nonexistent/dir/x.plan
expect "--out into a missing folder" 1
grep -q "No such file or directory" "$dir/err" || fail "--out: no reason given: $(cat "$dir/err")"

# Plans that are not plans: input errors at their line, never VALID or INVALID (goal).
run "$dartplan" solve "$domain" "$example" -q
cp "$dir/out" "$dir/good.plan"
{ echo junk; cat "$dir/good.plan"; } > "$dir/junk.plan"
head -c 2000 /dev/urandom > "$dir/random.plan"
: > "$dir/empty.plan"
"$dartplan" solve "$domain" "$example" -q --json > "$dir/answer.json"
sed 's/^0.000:/-1.000:/' "$dir/good.plan" > "$dir/negative.plan"
sed '1s/^0.000:/1e400:/' "$dir/good.plan" > "$dir/huge-time.plan"
for bad in junk random empty negative huge-time; do
  run "$dartplan" validate "$domain" "$example" "$dir/$bad.plan"
  expect "validate $bad" 1
done
for bad in "$dir/answer.json" "$dir" /dev/zero; do
  run "$dartplan" validate "$domain" "$example" "$bad"
  expect "validate $bad" 1
done
run "$dartplan" gantt "$domain" "$example" "$dir/junk.plan" --out "$dir/junk.png"
expect "gantt of junk" 1
run "$dartplan" analyze "$domain" "$example" "$dir/junk.plan"
expect "analyze of junk" 1

# Numeric options out of range: usage errors, exit 2 (--horizon -1 wrapped and hung).
for option in "--horizon -1" "--horizon 99999999999" "--memory-limit -5" "--time-limit -1" "--epsilon 0.0005"; do
  # shellcheck disable=SC2086
  run timeout 10 "$dartplan" solve "$domain" "$example" $option
  expect "solve $option" 2
done
run timeout 10 "$dartplan" generate --trains -1
expect "generate --trains -1" 2

# Legal numbers at the edges: a reasoned answer or a named limit, never an internal error.
run "$dartplan" solve "$domain" "$example" --epsilon 100 --time-limit 20
expect "--epsilon 100" 3
sed -E 's/\(= \(distance a b\) [0-9.]+\)/(= (distance a b) 99999999999999999999)/' "$example" > "$dir/huge.pddl"
sed -E 's/\(= \(distance a b\) [0-9.]+\)/(= (distance a b) 0.0000000000000000001)/' "$example" > "$dir/tiny.pddl"
for edge in huge tiny; do
  run "$dartplan" solve "$domain" "$dir/$edge.pddl" --time-limit 20
  expect "a $edge duration" 1
  grep -q "domain.pddl:[0-9]*:[0-9]*: error: the duration of" "$dir/err" || fail "a $edge duration: not located"
done

# --json without a plan still answers with an object.
run "$dartplan" generate --infeasible cut-route --out "$dir/infeasible.pddl"
run "$dartplan" solve "$domain" "$dir/infeasible.pddl" --json -q
expect "--json, unsolvable" 3
grep -q '"status": "unsolvable"' "$dir/out" || fail "--json, unsolvable: no status object: $(cat "$dir/out")"

# Trains that would have to pass where they cannot: no encoding claims a plan, and the
# projection onto the two trains proves there is none, naming them.
for encoding in parallel sequential causal; do
  run "$dartplan" solve "$domain" "$root/tests/fixtures/solve/no-pass-2-2.pddl" --encoding "$encoding" --time-limit 8
  expect "no-pass, $encoding" 3
  grep -q "t1 and t2 cannot both reach" "$dir/err" || fail "no-pass, $encoding: the trains are not named: $(cat "$dir/err")"
  grep -q "^cause: the tracks jw1–s1 and s1–je1 are not broad gauge$" "$dir/err" ||
    fail "no-pass, $encoding: the meter-only siding is not named: $(cat "$dir/err")"
done

# The certificate of that proof: written with --proof, re-checked by check-proof (exit 0); held
# against the twin with a dual-gauge siding (which has a plan) it proves nothing (exit 6); cut
# short it is an input error at its line (exit 1).
run "$dartplan" solve "$domain" "$root/tests/fixtures/solve/no-pass-2-2.pddl" --time-limit 8 --proof "$dir/no-pass.cert"
expect "--proof, no-pass" 3
run "$dartplan" check-proof "$domain" "$root/tests/fixtures/solve/no-pass-2-2.pddl" "$dir/no-pass.cert"
expect "check-proof, no-pass" 0
grep -q '^UNSOLVABLE' "$dir/out" || fail "check-proof, no-pass: $(cat "$dir/out")"
run "$dartplan" generate --mode route --loops 2 --trains 2 --seed 1 --infeasible deadlock --feasible-twin --out "$dir/twin.pddl"
run "$dartplan" generate --mode route --loops 2 --trains 2 --seed 1 --infeasible deadlock --out "$dir/deadlock.pddl"
run "$dartplan" solve "$domain" "$dir/deadlock.pddl" --time-limit 8 --proof "$dir/deadlock.cert"
expect "--proof, deadlock" 3
run "$dartplan" check-proof "$domain" "$dir/twin.pddl" "$dir/deadlock.cert"
expect "check-proof against the twin" 6
grep -q '^NOT PROVEN' "$dir/out" || fail "check-proof against the twin: $(cat "$dir/out")"
head -c 2000 "$dir/deadlock.cert" > "$dir/cut.cert"
run "$dartplan" check-proof "$domain" "$dir/deadlock.pddl" "$dir/cut.cert"
expect "check-proof of a cut certificate" 1
grep -q 'cut.cert:[0-9]*:[0-9]*: error' "$dir/err" || fail "check-proof of a cut certificate: no position: $(cat "$dir/err")"

if [ "$failures" -gt 0 ]; then
  echo "faults: $failures failures" >&2
  exit 1
fi
echo "faults: all cases passed" >&2
