// Springs, Clavet et al. 2005 §5.1-§5.2 (Algorithms 3 and 4):
//  1. every neighbour pair (r < h) of a viscoelastic material, in the same object (or none), without a
//     spring gets one, of rest length h (Algorithm 4);
//  2. viscoelastic and plastic springs yield: past the tolerable deformation gamma L the rest length
//     follows the length at rate alpha (updateRestLength); a viscoelastic spring whose rest length
//     passes h goes, and a spring stretched past its break ratio breaks;
//  3. each spring moves its ends by D = dt^2 k (1 - L/h) (L - r) r_hat (Algorithm 3), half to each.
// Deviations from the paper: object springs (jelly, dough) use D = dt^2 k (L - r) r_hat, without the
// (1 - L/h) factor that would make springs near h length almost powerless; the displacement between
// particles of different mass is split in inverse proportion to mass; springs are processed in store
// order (Gauss-Seidel), so the result is deterministic.
#include "apply_springs.h"

#include <algorithm>
#include <cmath>

#include "material_table.h"
#include "neighbor_grid.h"
#include "particle_store.h"
#include "spring_store.h"

namespace fluid {
namespace {

Plasticity materialPlasticity(const MaterialDef& d) {
    Plasticity p;
    p.yieldStretch = d.yieldRatio;
    p.rateStretch = d.plasticity;
    p.yieldCompression = d.yieldRatioCompression >= 0.0f ? d.yieldRatioCompression : d.yieldRatio;
    p.rateCompression = d.plasticityCompression >= 0.0f ? d.plasticityCompression : d.plasticity;
    return p;
}

// Step 1: viscoelastic springs between new neighbour pairs.
void formViscoelasticSprings(PassContext& ctx, SpringStore& springs, CellBuffer& cell) {
    const ParticleStore& p = ctx.particles;
    const MaterialTable& mt = ctx.materials;
    const float h2 = ctx.radius * ctx.radius;
    for (const CellRun& run : ctx.grid.runs()) {
        bool any = false;
        for (int a = run.begin; a < run.end && !any; ++a) any = mt.def(p.material[a]).springStiffness > 0.0f;
        if (!any) continue;
        const int self0 = cell.gather(ctx.grid, run, p.position.data());
        const int n = cell.count;
        for (int a = run.begin; a < run.end; ++a) {
            const MaterialId m = p.material[a];
            const MaterialDef& def = mt.def(m);
            if (def.springStiffness <= 0.0f) continue;
            const int ci = self0 + (a - run.begin);
            for (int c = ci + 1; c < n; ++c) {
                const int j = cell.index[c];
                if (p.material[j] != m || (p.object[j] != p.object[a] && !def.springsAcrossObjects)) continue;
                const float dx = cell.x[c] - cell.x[ci], dy = cell.y[c] - cell.y[ci];
                if (dx * dx + dy * dy >= h2) continue;
                if (springs.findViscoelastic(p.slot[a], p.slot[j]) >= 0) continue;
                springs.add(p.slot[a], p.slot[j], ctx.radius, def.springStiffness * ctx.springScale, SpringKind::viscoelastic,
                            materialPlasticity(def), 0.0f, p.object[a]);
            }
        }
    }
}

}  // namespace

void applySprings(PassContext& ctx, SpringStore& springs, SpringScratch& scratch) {
    ParticleStore& p = ctx.particles;
    const MaterialTable& mt = ctx.materials;
    bool viscoelastic = false;
    for (int m = 0; m < mt.size(); ++m) viscoelastic |= mt.def(m).springStiffness > 0.0f;
    if (viscoelastic) formViscoelasticSprings(ctx, springs, scratch.cell);

    const float h = ctx.radius, dt = ctx.dt, dt2 = dt * dt;
    // Downwards, so that a removal (the last spring moves into the hole) never skips a spring.
    for (int k = springs.size() - 1; k >= 0; --k) {
        const int a = p.indexOfSlot(springs.slotA[k]);
        const int b = p.indexOfSlot(springs.slotB[k]);
        const Vec2 d = p.position[b] - p.position[a];
        const float r = length(d);
        const SpringKind kind = springs.kind[k];
        float& rest = springs.rest[k];
        if (kind != SpringKind::elastic) rest = updateRestLength(rest, r, springs.plasticity[k], dt);
        const float br = springs.breakRatio[k];
        if ((kind == SpringKind::viscoelastic && rest > h) || (br > 0.0f && r > br * rest)) {
            springs.remove(k);
            continue;
        }
        if (r < 1e-6f * h) continue;  // no direction
        const float factor = kind == SpringKind::viscoelastic ? 1.0f - rest / h : 1.0f;
        // Stiffer than the substep takes: capped (the profile reports it), softer but stable.
        const float kSpring = std::min(springs.stiffness[k], ctx.springCap);
        const float magnitude = dt2 * kSpring * factor * (rest - r);
        const float massA = mt.mass[p.material[a]], massB = mt.mass[p.material[b]];
        const float shareB = massA / (massA + massB);
        const Vec2 push = (magnitude / r) * d;  // along r_hat from a to b
        p.position[a] = p.position[a] - (1.0f - shareB) * push;
        p.position[b] = p.position[b] + shareB * push;
    }
}

}  // namespace fluid
