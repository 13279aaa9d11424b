#!/usr/bin/env bash
# Installs, builds and solves the paper's six-point example: the plan on stdout, progress on stderr.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh" >&2  # build output on stderr: stdout carries only the plan
"$root/build/dartplan" solve "$root/domains/railway/domain.pddl" "$root/problems/railway/example.pddl"
