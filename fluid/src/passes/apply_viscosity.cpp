// Viscosity, Clavet et al. 2005 §5.3, Algorithm 5: for each pair i < j with q = r_ij / h < 1 and
// inward radial velocity u = (v_i - v_j) . r_hat_ij > 0, the impulse I = dt (1 - q) (sigma u + beta u^2)
// r_hat_ij is taken from i and given to j (half each for equal masses).
// Deviations from the paper: (1) it runs after prediction, on the grid built at the predicted
// positions, and then re-predicts x = xPrev + dt v; to first order in dt this equals the paper's
// order (viscosity, then prediction) and it saves a second grid build per substep; (2) the impulses
// on particle i from its pairs are summed and applied after its pair loop (so the loop vectorises);
// pairs of different materials use the mean sigma and beta, and split I in inverse proportion to
// mass, which conserves momentum exactly. Cells go in row-major order; on several threads RowPipeline
// keeps exactly that order's result.
#include "apply_viscosity.h"

#include <cmath>

#include "material_table.h"
#include "parallel_loops.h"
#include "particle_store.h"
#include "row_pipeline.h"
#include "simd_dispatch.h"

namespace fluid {
namespace {

FLUID_PAIR_LOOPS void viscousCell(PassContext& ctx, ViscosityScratch& s, const CellRun& run) {
    CellBuffer& b = s.cell;
    ParticleStore& p = ctx.particles;
    const MaterialTable& mt = ctx.materials;
    const int self0 = b.gather(ctx.grid, run, p.position.data());
    const int n = b.count;
    const std::size_t un = static_cast<std::size_t>(n);
    ensureSize(s.vx, un);
    ensureSize(s.vy, un);
    ensureSize(s.sigma, un);
    ensureSize(s.beta, un);
    ensureSize(s.mass, un);
    for (int c = 0; c < n; ++c) {
        const int j = b.index[c];
        const MaterialId m = p.material[j];
        s.vx[c] = p.velocity[j].x;
        s.vy[c] = p.velocity[j].y;
        s.sigma[c] = mt.sigma[m];
        s.beta[c] = mt.beta[m];
        s.mass[c] = mt.mass[m];
    }
    const float inverseH = 1.0f / ctx.radius, dt = ctx.dt, tiny = 1e-6f * ctx.radius;
    const float* __restrict bx = b.x.data();
    const float* __restrict by = b.y.data();
    float* __restrict vx = s.vx.data();
    float* __restrict vy = s.vy.data();
    const float* __restrict sg = s.sigma.data();
    const float* __restrict bt = s.beta.data();
    const float* __restrict ms = s.mass.data();
    for (int a = run.begin; a < run.end; ++a) {
        const int ci = self0 + (a - run.begin);
        const float xi = bx[ci], yi = by[ci], vxi = vx[ci], vyi = vy[ci];
        const float sigmaI = sg[ci], betaI = bt[ci], massI = ms[ci];
        float dvx = 0.0f, dvy = 0.0f;
        // Candidates are in increasing particle index, so slots after ci are exactly the pairs j > i.
        for (int c = ci + 1; c < n; ++c) {
            const float dx = bx[c] - xi, dy = by[c] - yi;
            const float r = std::sqrt(dx * dx + dy * dy);
            const float q = r * inverseH;
            const float inverseR = 1.0f / (r > tiny ? r : tiny);
            const float u = ((vxi - vx[c]) * dx + (vyi - vy[c]) * dy) * inverseR;
            const float active = (q < 1.0f && u > 0.0f) ? 1.0f : 0.0f;
            const float impulse = active * dt * (1.0f - q) *
                                  (0.5f * (sigmaI + sg[c]) * u + 0.5f * (betaI + bt[c]) * u * u);
            const float shareJ = massI / (massI + ms[c]);
            const float ix = impulse * dx * inverseR, iy = impulse * dy * inverseR;
            vx[c] += shareJ * ix;
            vy[c] += shareJ * iy;
            dvx -= (1.0f - shareJ) * ix;
            dvy -= (1.0f - shareJ) * iy;
        }
        vx[ci] += dvx;
        vy[ci] += dvy;
    }
    for (int c = 0; c < n; ++c) p.velocity[b.index[c]] = Vec2{vx[c], vy[c]};
}

}  // namespace

void applyViscosity(PassContext& ctx, std::vector<ViscosityScratch>& scratch) {
    ctx.rows->run(*ctx.tasks, ctx.grid, [&](const CellRun& run, int worker) {
        viscousCell(ctx, scratch[static_cast<std::size_t>(worker)], run);
    });
    ParticleStore& p = ctx.particles;
    forEachParticleRange(*ctx.tasks, p.size(), [&](int begin, int end) {
        for (int i = begin; i < end; ++i) p.position[i] = p.previous[i] + ctx.dt * p.velocity[i];
    });
}

}  // namespace fluid
