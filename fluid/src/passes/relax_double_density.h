// Double density relaxation of Clavet et al. 2005 §4 (Algorithm 2).
#pragma once
#include <vector>
#include "cell_buffer.h"
#include "pass_context.h"
namespace fluid {

/// Scratch of the relaxation pass, one per worker, each on cache lines of its own: gather() writes the
/// buffer's counts every cell, and where two workers' entries shared a line it crossed between the
/// cores on every cell (dam_break 50k, 2 threads: 68 -> 60 ns per particle and substep).
struct alignas(64) RelaxationScratch {
    CellBuffer cell;
    std::vector<float> mass;  ///< candidate masses (only when materials differ in mass)
    std::vector<float> distance, weight;  ///< per candidate r and 1 - r/h of the particle being relaxed
};

/// One Gauss-Seidel sweep of double density relaxation over all particles, cell by cell in row-major
/// order (on several threads through ctx.rows); scratch holds one entry per worker of ctx.tasks.
void relaxDoubleDensity(PassContext& ctx, std::vector<RelaxationScratch>& scratch);

/// Clavet's density and near-density of n particles at the given positions, with a neighbour search
/// of its own (allocates: for measurements and queries, not for the step loop).
void measureDensities(const Vec2* positions, int n, float radius, std::vector<float>& density,
                      std::vector<float>& nearDensity);
}
