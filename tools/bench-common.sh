# Sourced by the railway benchmarks (tools/bench-*.sh): where things are, the paper's scale
# groups, and a median. Expects `name` (the benchmark's name, for messages) to be set.
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
railway="${SUITE:-$root/../shared/benchmarks/railway}"  # SUITE: another suite of that layout
domain="${DOMAIN:-$root/domains/railway/domain.pddl}"
[ -d "$railway" ] || { echo "$name: $railway is absent; nothing to measure" >&2; exit 0; }
[ -x "$root/build/dartplan" ] || "$root/tools/setup.sh" >/dev/null

# p1..p10 are S1, ..., p91..p100 VL3; p101..p200 the same groups, disrupted.
groups=(S1 S2 M1 M2 L1 L2 L3 VL1 VL2 VL3)
kind_of() { if [ "$1" -gt 100 ]; then echo disrupted; else echo nominal; fi; }
group_of() { echo "${groups[$(( ($1 - 1) % 100 / 10 ))]}"; }
# The median of the numbers on stdin, "-" for none.
median() { sort -g | awk '{v[NR] = $1} END {if (NR == 0) print "-"; else print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
machine() { echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"; }
