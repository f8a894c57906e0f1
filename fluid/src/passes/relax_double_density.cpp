// Double density relaxation, Clavet et al. 2005 §4, Algorithm 2. For each particle i:
//   rho = sum (1-q)^2, rhoNear = sum (1-q)^3 over neighbours j (q = r_ij / h < 1),
//   P = k (rho - rho0), PNear = kNear rhoNear,
//   D = dt^2 (P (1-q) + PNear (1-q)^2) r_hat_ij, j moves by +D/2 and i by -D/2.
// Processed cell by cell: a cell's 3x3 candidates are copied into a packed buffer (CellBuffer), its
// particles relax in order against the buffer, and the buffer is written back; since nothing else
// touches those particles meanwhile this is exactly the paper's sequential Gauss-Seidel sweep, in
// row-major cell order, bottom-up; on several threads RowPipeline keeps exactly that order's result.
// Deviations from the paper: (1) between particles of different mass the displacement is split in
// inverse proportion to mass (momentum is conserved; equal masses give the paper's halves);
// (2) coincident particles (r ~ 0, no direction) are pushed apart along a direction fixed by their
// handles, so that two particles spawned on the same spot separate deterministically; (3) walls and
// solids count as fluid at rest (BoundarySample, BoundaryKernel): they add density to the particles
// near them and push them away with the particle's own pressure, only ever repelling; the push's
// momentum is recorded in the sample for the solid's reaction. The paper has no boundary density,
// which leaves particles next to walls short of neighbours (low density, wrong pressure); (4) particles
// of elastic and plastic objects never pull on their neighbours (no surface tension in a solid).
#include "relax_double_density.h"

#include <cmath>

#include "boundary_kernel.h"
#include "boundary_samples.h"
#include "coincident_direction.h"
#include "material_table.h"
#include "particle_store.h"
#include "row_pipeline.h"
#include "simd_dispatch.h"

namespace fluid {
namespace {

// Below this distance (in h) a pair has no usable direction.
constexpr float kCoincident = 1e-5f;

// max(a, b) written as a select: std::fmax's NaN rules keep GCC from vectorising the pair loops.
inline float maxOf(float a, float b) { return a > b ? a : b; }

// Density sums of one particle against the buffer (its own slot contributes (1-0)^2 = 1 and
// (1-0)^3 = 1, removed afterwards so the loop needs no branch). Counts near-coincident candidates.
// With kKeep, each candidate's distance r and kernel weight u = 1 - r/h go to keepR and keepU, so the
// displacement loop that follows (same positions) need not take the square roots again.
template <bool kKeep>
inline void densitySums(const CellBuffer& b, int n, float xi, float yi, float inverseH, float& rho,
                        float& rhoNear, int& coincident, float* __restrict keepR = nullptr,
                        float* __restrict keepU = nullptr) {
    float d = 0.0f, dn = 0.0f;
    float close = 0.0f;  // float, so the loop has one vector type
    const float* __restrict bx = b.x.data();
    const float* __restrict by = b.y.data();
    for (int c = 0; c < n; ++c) {
        const float dx = bx[c] - xi, dy = by[c] - yi;
        const float r = std::sqrt(dx * dx + dy * dy);
        const float u = maxOf(1.0f - r * inverseH, 0.0f);
        const float u2 = u * u;
        d += u2;
        dn += u2 * u;
        close += (r * inverseH < kCoincident) ? 1.0f : 0.0f;
        if (kKeep) {
            keepR[c] = r;
            keepU[c] = u;
        }
    }
    rho = d - 1.0f;
    rhoNear = dn - 1.0f;
    coincident = static_cast<int>(close) - 1;
}

template <bool kUniformMass>
FLUID_PAIR_LOOPS void relaxCell(PassContext& ctx, RelaxationScratch& s, const CellRun& run) {
    CellBuffer& b = s.cell;
    ParticleStore& p = ctx.particles;
    const MaterialTable& mt = ctx.materials;
    const int self0 = b.gather(ctx.grid, run, p.position.data());
    const float h = ctx.radius, inverseH = 1.0f / h, dt2 = ctx.dt * ctx.dt;
    const int real = b.count;
    // Whole vectors only: the remainder iterations and their bookkeeping cost more than the dummies.
    const int n = b.padTo(kPairLoopPadding, kPaddingOffset * h);
    if (!kUniformMass) {
        ensureSize(s.mass, static_cast<std::size_t>(n));
        for (int c = 0; c < real; ++c) s.mass[c] = mt.mass[p.material[b.index[c]]];
        for (int c = real; c < n; ++c) s.mass[c] = 1.0f;  // dummies: any positive mass
    }
    float* __restrict bx = b.x.data();
    float* __restrict by = b.y.data();
    BoundarySamples* walls = ctx.boundaries && !ctx.boundaries->empty() ? ctx.boundaries : nullptr;
    ensureSize(s.distance, static_cast<std::size_t>(n));
    ensureSize(s.weight, static_cast<std::size_t>(n));
    float* __restrict kr = s.distance.data();
    float* __restrict ku = s.weight.data();
    for (int a = run.begin; a < run.end; ++a) {
        const int ci = self0 + (a - run.begin);
        const float xi = bx[ci], yi = by[ci];
        float rho, rhoNear;
        int coincident;
        densitySums<true>(b, n, xi, yi, inverseH, rho, rhoNear, coincident, kr, ku);
        int sample0 = 0, sample1 = 0;
        if (walls) {
            sample0 = walls->start[a];
            sample1 = walls->start[a + 1];
            for (int k = sample0; k < sample1; ++k) {
                const BoundarySample& w = walls->samples[k];
                const BoundaryKernel::Weights kw = ctx.boundaryKernel->at(surfaceDistance(w, xi, yi));
                rho += kw.density;
                rhoNear += kw.nearDensity;
            }
        }
        const MaterialId m = p.material[a];
        const float nearPressure = mt.nearStiffness[m] * rhoNear;
        float pressure = mt.stiffness[m] * (rho - mt.pressureRest[m]);
        // Cohesion: the pressure may fall below the virial zero -(B/A) PNear by cohesion times its
        // largest possible fall, k rho0 (so cohesion 1 never clamps). An object's particles never pull:
        // its springs hold its shape, and surface tension would squeeze it out of its rest shape.
        const float cohesion = p.object[a] >= 0 ? 0.0f : mt.cohesion[m];
        if (cohesion < 1.0f)
            pressure = maxOf(pressure, -ctx.nearToPressure * nearPressure -
                                           cohesion * mt.stiffness[m] * mt.pressureRest[m]);
        const float massI = kUniformMass ? 0.0f : mt.mass[m];
        float sx = 0.0f, sy = 0.0f;
        for (int c = 0; c < n; ++c) {
            const float dx = bx[c] - xi, dy = by[c] - yi;
            const float r = kr[c], u = ku[c];  // from the density loop, over the same positions
            // D / r, so that D r_hat = (D / r) (dx, dy); the self slot has dx = dy = 0.
            const float perLength = dt2 * (pressure * u + nearPressure * u * u) / maxOf(r, kCoincident * h);
            const float shareJ = kUniformMass ? 0.5f : massI / (massI + s.mass[c]);
            const float ddx = perLength * dx, ddy = perLength * dy;
            bx[c] += shareJ * ddx;
            by[c] += shareJ * ddy;
            sx -= (1.0f - shareJ) * ddx;
            sy -= (1.0f - shareJ) * ddy;
        }
        const float massA = mt.mass[m];
        for (int k = sample0; k < sample1; ++k) {
            BoundarySample& w = walls->samples[k];
            const BoundaryKernel::Weights kw = ctx.boundaryKernel->at(surfaceDistance(w, xi, yi));
            const float push = dt2 * maxOf(pressure * kw.push + nearPressure * kw.nearPush, 0.0f);
            sx += push * w.normal.x;
            sy += push * w.normal.y;
            recordPush(w, push, massA, ctx.dt);
        }
        bx[ci] += sx;
        by[ci] += sy;
        if (coincident > 0) {
            // Rare: separate each coincident pair by a fixed fraction of the spacing.
            const float push = 0.05f * ctx.spacing;
            for (int c = 0; c < real; ++c) {
                if (c == ci) continue;
                const float dx = bx[c] - bx[ci], dy = by[c] - by[ci];
                if (std::sqrt(dx * dx + dy * dy) >= kCoincident * h) continue;
                const Vec2 dir = coincidentPairDirection(p.slot[a], p.slot[b.index[c]]);
                bx[c] += push * dir.x;
                by[c] += push * dir.y;
                bx[ci] -= push * dir.x;
                by[ci] -= push * dir.y;
            }
        }
    }
    b.scatter(p.position.data());
}

}  // namespace

void relaxDoubleDensity(PassContext& ctx, std::vector<RelaxationScratch>& scratch) {
    const bool uniform = ctx.materials.uniformMass();
    ctx.rows->run(*ctx.tasks, ctx.grid, [&](const CellRun& run, int worker) {
        if (uniform) relaxCell<true>(ctx, scratch[static_cast<std::size_t>(worker)], run);
        else relaxCell<false>(ctx, scratch[static_cast<std::size_t>(worker)], run);
    });
}

FLUID_PAIR_LOOPS void measureDensities(const Vec2* positions, int n, float radius, std::vector<float>& density,
                      std::vector<float>& nearDensity) {
    NeighborGrid grid;
    grid.build(positions, n, radius);
    std::vector<Vec2> sorted(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) sorted[i] = positions[grid.order()[i]];
    density.assign(static_cast<std::size_t>(n), 0.0f);
    nearDensity.assign(static_cast<std::size_t>(n), 0.0f);
    CellBuffer cell;
    const float inverseH = 1.0f / radius;
    for (const CellRun& run : grid.runs()) {
        const int self0 = cell.gather(grid, run, sorted.data());
        const int count = cell.count;
        for (int a = run.begin; a < run.end; ++a) {
            const int ci = self0 + (a - run.begin);
            const int original = grid.order()[a];
            int coincident;
            densitySums<false>(cell, count, cell.x[ci], cell.y[ci], inverseH, density[original],
                               nearDensity[original], coincident);
        }
    }
}

}  // namespace fluid
