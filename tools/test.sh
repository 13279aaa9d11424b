#!/usr/bin/env bash
# Installs, builds and runs the whole test suite (CTest). Exits non-zero on any failure.
# Slow benchmarks carry the CTest label "bench" and are not part of this run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh"
cd "$root/build"
ctest --output-on-failure -j2 -LE bench "$@"
