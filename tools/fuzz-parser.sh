#!/usr/bin/env bash
# Fuzzes the PDDL parser with libFuzzer (clang, AddressSanitizer, UBSan) for SECONDS
# (default 600). The corpus grows in fuzz-corpus/ and crashing inputs land in fuzz-artifacts/.
# Seeds: the project's PDDL files, and small files of ../shared when it is there.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-600}"
jobs="${FUZZ_JOBS:-2}"

if ! command -v clang++ >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq clang libclang-rt-dev
fi
"$root/tools/setup.sh" >/dev/null  # the packages the libraries need
cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDARTPLAN_FUZZ=ON -DDARTPLAN_BUILD_TESTS=OFF >/dev/null
cmake --build "$root/build-fuzz" --target parser_fuzz -j2

corpus="$root/fuzz-corpus"
artifacts="$root/fuzz-artifacts"
mkdir -p "$corpus" "$artifacts"
if [ -z "$(ls -A "$corpus")" ]; then
  find "$root/domains" "$root/problems" -name '*.pddl' -exec cp {} "$corpus/" \;
  if [ -d "$root/../shared/benchmarks" ]; then
    mapfile -t seeds < <(find "$root/../shared/benchmarks" -name '*.pddl' -size -12k | sort)
    for f in "${seeds[@]:0:200}"; do cp "$f" "$corpus/$(echo "$f" | md5sum | cut -c1-12).pddl"; done
  fi
fi
cd "$artifacts"  # libFuzzer writes its per-job logs (fuzz-N.log) here
"$root/build-fuzz/tests/fuzz/parser_fuzz" "$corpus" -artifact_prefix="$artifacts/" \
  -max_total_time="$seconds" -max_len=16384 -timeout=10 -rss_limit_mb=4096 \
  -jobs="$jobs" -workers="$jobs" -print_final_stats=1
