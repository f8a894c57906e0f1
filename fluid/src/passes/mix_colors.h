// Colour mixing between neighbours (MaterialDef::colorMixing; not part of Clavet et al. 2005, it is
// what LiquidFun offers for dye and paint effects): once per step, on the grid of the last substep.
#pragma once

#include <cstdint>
#include <vector>

namespace fluid {

class MaterialTable;
class NeighborGrid;
class ParticleStore;

/// Moves the colours of every pair within h toward each other: each channel of both by
/// d = round(s/2 (c_j - c_i)), s = min(1, dt rate (1 - r/h)) with rate the pair's mean, i taking +d
/// and j -d, so each channel's sum is conserved exactly. Pairs go in cell order on one thread
/// (deterministic). Skipped when the particles no longer match the grid (some were removed since it
/// was built). candidates: scratch.
void mixColors(ParticleStore& particles, const NeighborGrid& grid, const MaterialTable& materials, float radius,
               float dt, std::vector<int>& candidates);

}  // namespace fluid
