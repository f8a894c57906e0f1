// FLUID_PAIR_LOOPS marks the functions that hold the hot pair loops (a particle against its cell's
// candidates). On x86-64 with GCC or Clang they are compiled twice, for the baseline instruction set
// (SSE2, four floats a vector) and for AVX2 (eight), and the loader picks the AVX2 copy on a CPU that
// has it: the default build still runs on any x86-64 machine. The two copies sum a particle's
// neighbours in a different order, so results are bit-identical from run to run and across thread
// counts on one machine, but an AVX2 and a pre-AVX2 machine differ by rounding; a build that needs
// the same bits on every x86-64 CPU sets -DFLUID_SIMD_DISPATCH=OFF (CMake), and -march=native
// (FLUID_NATIVE) makes the second copy pointless, so it switches dispatch off too.
// Measured on the 2-core AMD EPYC test machine, dam_break 50k particles, one thread: the double
// density relaxation took 84 ns per particle and substep with SSE2 and 65 with AVX2; an AVX-512
// copy took 70-78 (its loops are too short for 16 lanes), so there is none.
#pragma once

#if defined(FLUID_SIMD_DISPATCH) && (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && \
    defined(__ELF__)
#define FLUID_PAIR_LOOPS __attribute__((target_clones("avx2", "default")))
#else
#define FLUID_PAIR_LOOPS
#endif
