// Colour mixing; see mix_colors.h.
#include "mix_colors.h"

#include <algorithm>
#include <cmath>

#include "material_table.h"
#include "neighbor_grid.h"
#include "particle_store.h"

namespace fluid {

void mixColors(ParticleStore& p, const NeighborGrid& grid, const MaterialTable& mt, float radius, float dt,
               std::vector<int>& candidates) {
    if (static_cast<int>(grid.order().size()) != p.size()) return;
    const float inverseH = 1.0f / radius;
    for (const CellRun& run : grid.runs()) {
        candidates.clear();
        grid.gatherCandidates(run.cellX, run.cellY, candidates);
        for (int i = run.begin; i < run.end; ++i) {
            const float rateI = mt.colorMixing[p.material[static_cast<std::size_t>(i)]];
            for (int j : candidates) {
                if (j <= i) continue;
                const float rate = 0.5f * (rateI + mt.colorMixing[p.material[static_cast<std::size_t>(j)]]);
                if (rate <= 0.0f) continue;
                const Vec2 d = p.position[static_cast<std::size_t>(j)] - p.position[static_cast<std::size_t>(i)];
                const float q = length(d) * inverseH;
                if (q >= 1.0f) continue;
                const float half = 0.5f * std::min(1.0f, dt * rate * (1.0f - q));
                std::uint32_t& ci = p.color[static_cast<std::size_t>(i)];
                std::uint32_t& cj = p.color[static_cast<std::size_t>(j)];
                std::uint32_t newI = 0, newJ = 0;
                for (int shift = 0; shift < 32; shift += 8) {
                    const int a = static_cast<int>((ci >> shift) & 0xffu), b = static_cast<int>((cj >> shift) & 0xffu);
                    const int step = static_cast<int>(std::lround(half * static_cast<float>(b - a)));
                    newI |= static_cast<std::uint32_t>(a + step) << shift;
                    newJ |= static_cast<std::uint32_t>(b - step) << shift;
                }
                ci = newI;
                cj = newJ;
            }
        }
    }
}

}  // namespace fluid
