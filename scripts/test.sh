#!/usr/bin/env bash
# Quick start: installs missing Debian packages, builds everything into build/ and runs the whole test
# suite with ctest; exits with ctest's status.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/install_deps.sh
fluid_install_deps

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFLUID_BUILD_TESTS=ON
cmake --build build -j"$(nproc)"
status=0
ctest --test-dir build --output-on-failure -j2 || status=$?
exit "$status"
