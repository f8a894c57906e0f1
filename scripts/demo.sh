#!/usr/bin/env bash
# Quick start: installs missing Debian packages, builds Release into build/, runs the dam-break demo and
# writes its PNG frames to frames/dam_break/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/install_deps.sh
fluid_install_deps

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFLUID_BUILD_DEMOS=ON
cmake --build build --target fluid-demo -j"$(nproc)"
build/bin/fluid-demo --scene dam_break --frames frames/dam_break --every 2
echo "demo.sh: frames are in $root/frames/dam_break/ (dam_break_00000.png, ...)"
