#!/usr/bin/env bash
# Installs, builds and runs dartplan on the paper's six-point example.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh"
"$root/build/dartplan" check "$root/domains/railway/domain.pddl" "$root/problems/railway/example.pddl"
