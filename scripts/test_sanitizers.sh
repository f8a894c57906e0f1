#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer and UndefinedBehaviorSanitizer (Release flags, so the
# numerics match the normal build) into build-sanitizers/ and runs it; any report fails the run.
# The installed-package test is left out: its consumer would need the sanitizer runtime too.
# FLUID_SIMD_DISPATCH=OFF: this run takes the baseline (SSE2) pair loops, scripts/test.sh the AVX2 ones
# on a CPU that has AVX2, so CI checks both copies (src/passes/simd_dispatch.h).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/install_deps.sh
fluid_install_deps

flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B build-sanitizers -DCMAKE_BUILD_TYPE=Release -DFLUID_BUILD_TESTS=ON -DFLUID_BUILD_BENCH=OFF \
      -DFLUID_SIMD_DISPATCH=OFF \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build build-sanitizers -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-sanitizers --output-on-failure -j2 --timeout 900 -E "installed package"
