#!/usr/bin/env bash
# Installs what the build and the tests need (Debian 12 packages, only those missing; GNU parallel
# for the test of distributed benchmark runs), then configures and builds dartplan in build/
# (Release, 2 jobs). Sourced or run by run.sh and test.sh.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
packages=(g++ cmake make pkg-config libz3-dev libboost-dev libboost-program-options-dev libfmt-dev
          libgtest-dev nlohmann-json3-dev python3 python3-matplotlib parallel)

missing=()
for package in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)"
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done
if ((${#missing[@]} > 0)); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [[ "$(id -u)" == 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

mkdir -p "$root/build"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release > "$root/build/configure.log" 2>&1 ||
  { cat "$root/build/configure.log" >&2; exit 1; }
cmake --build "$root/build" -j2
