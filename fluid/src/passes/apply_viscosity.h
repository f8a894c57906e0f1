// Viscosity impulses of Clavet et al. 2005 §5.3 (Algorithm 5).
#pragma once
#include <vector>
#include "cell_buffer.h"
#include "pass_context.h"
namespace fluid {

/// Scratch of the viscosity pass, one per worker, each on cache lines of its own (as RelaxationScratch).
struct alignas(64) ViscosityScratch {
    CellBuffer cell;
    std::vector<float> vx, vy, sigma, beta, mass;
};

/// Applies pairwise radial viscosity impulses to velocities (cells in row-major order), then
/// re-predicts x = xPrev + dt v; scratch holds one entry per worker of ctx.tasks.
void applyViscosity(PassContext& ctx, std::vector<ViscosityScratch>& scratch);
}
