// Position Based Fluids, Macklin & Mueller 2013 ("Position Based Fluids", ACM TOG 32(4)): the density
// constraint solve of Algorithm 1 (§6), lines 8-19, and the XSPH viscosity of its line 22 (§5, eq. 17).
// Each particle i has a density constraint C_i = rho_i / rho0 - 1 (§3, eq. 1) on Clavet's kernel
// W = (1 - r/h)^2, whose gradient grad_i W_ij = (2/h)(1 - r/h) (x_j - x_i)/r stays nonzero as r -> 0,
// as the paper asks of its spiky gradient kernel. Per iteration (Jacobi, as in the paper):
//   (a) lambda_i = -C_i / (sum_k |grad_k C_i|^2 + eps)                          (§3, eqs. 8, 9, 11)
//   (b) dp_i = (1/rho0) sum_j (lambda_i + lambda_j + s_corr) grad_i W_ij,
//       s_corr = -k (W_ij / W(dq))^n                                             (§3-4, eqs. 12-14)
//   (c) x_i += dp_i                                                              (Algorithm 1, line 17)
// (a) and (b) each run over the grid's cells in parallel: a cell's 3x3 candidates are gathered into a
// CellBuffer, and each particle writes only its own lambda or dp, so the result does not depend on
// the worker count.
//
// Units. rho is Clavet's dimensionless kernel sum (self excluded, as the library measures it), rho0 the
// material's restDensity (the lattice density, not Clavet's pressureRest, which carries the
// near-pressure offset: PBF has no near-pressure to offset). Multipliers are stored as
// lambda~ = lambda / (h^2 rho0 / 4); with u = 1 - r/h and n_ij the unit vector from i to j, (a) and (b)
// read
//   lambda~_i = -C_i / (D_i + relaxation),  D_i = (|sum_j u_ij n_ij|^2 + sum_j u_ij^2) / rho0,
//   dp_i      = (h/2) sum_j (lambda~_i + lambda~_j + s~_ij) u_ij n_ij,
// D_i is 1 on the rest lattice, so `relaxation` (the paper's eps) and s~ = s_corr / (h^2 rho0 / 4) are
// fractions of the rest state's own terms and mean the same at any spacing.
//
// Deviations from the paper: (1) Walls and solids count as fluid at rest (BoundarySample,
// BoundaryKernel, as in the Clavet pass): their virtual particles add to rho_i and to i's gradient sum
// (their sum of u n_ib is -push along the surface normal), but they do not move and have no constraint
// of their own (lambda_b = 0, infinite mass): D_i's second sum leaves them out, and a surface pushes
// with dp = -(h/2) lambda~_i push along its normal, only ever out of the solid, never pulling; the
// push is recorded in the sample (push, impulse) for friction and the solid's reaction. Giving the
// virtual particles the particle's own multiplier instead (as the Clavet pass does with its pressure)
// pushed twice as hard and kept the layer next to a floor jittering: a 3,200-particle pool held 1.8 J
// of kinetic energy after 5 s, against 0.04 J this way (4 substeps x 4 iterations, no s_corr or XSPH). The paper collides with solids inside the
// iteration loop (line 14); here the collisions (solids, container) run once after the relaxation, as
// for the Clavet pass. (2) Between particles of different mass each pair's correction is split in
// inverse proportion to mass (factor 2 m_j / (m_i + m_j), 1 for equal masses), which conserves
// momentum; D_i ignores masses (exact for equal masses). (3) A positive multiplier (tension, C_i < 0)
// is scaled by the material's cohesion (1 = the paper's two-sided constraint, 0 = only ever pushing),
// and by 0 for the particles of elastic and plastic objects, whose springs hold their shape. (4) s~
// has no boundary term. (5) Coincident particles (r ~ 0) are separated along a direction fixed by their
// handles, as in the Clavet pass. (6) XSPH is normalised by rho0 (v_i += (c / rho0) sum_j (v_j - v_i)
// W_ij), so c is the share of the way to the neighbours' weighted mean velocity at any spacing; it
// reads the old velocities and writes new ones (Jacobi), and pairs of different mass are weighted as
// in (2). (7) No vorticity confinement (§5, eqs. 15-16).
#include "relax_position_based.h"

#include <array>
#include <cmath>
#include <utility>

#include "boundary_kernel.h"
#include "boundary_samples.h"
#include "coincident_direction.h"
#include "material_table.h"
#include "parallel_loops.h"
#include "particle_store.h"
#include "simd_dispatch.h"

namespace fluid {
namespace {

// Below this distance (in h) a pair has no usable direction.
constexpr float kCoincident = 1e-5f;

// max(a, b) written as a select (std::fmax's NaN rules keep GCC from vectorising the pair loops).
inline float maxOf(float a, float b) { return a > b ? a : b; }

// The substep's constants of the constraint solve.
struct Constants {
    float h = 0.0f, inverseH = 0.0f, tiny = 0.0f;  // tiny: the smallest distance taken as a direction [m]
    float relaxation = 0.0f;
    float corrK = 0.0f;           // artificial pressure k (0 = off)
    float corrInverseWq = 0.0f;   // 1 / W(dq)
    int corrN = 1;
    float coincidentPush = 0.0f;  // separation of a coincident pair per iteration [m]
};

Constants constantsOf(const PassContext& ctx) {
    const PositionBasedDef& d = ctx.def.solver.positionBased;
    Constants k;
    k.h = ctx.radius;
    k.inverseH = 1.0f / ctx.radius;
    k.tiny = kCoincident * ctx.radius;
    k.relaxation = d.relaxation;
    k.corrK = d.artificialPressure;
    const float uq = 1.0f - d.artificialPressureDistance;
    k.corrInverseWq = 1.0f / (uq * uq);
    k.corrN = d.artificialPressureExponent;
    k.coincidentPush = 0.05f * ctx.spacing;
    return k;
}

// (a): the multiplier of every particle of one cell.
FLUID_PAIR_LOOPS void lambdaCell(PassContext& ctx, const Constants& k, PositionBasedWorker& s, const CellRun& run,
                float* __restrict lambdaOut) {
    CellBuffer& b = s.cell;
    const ParticleStore& p = ctx.particles;
    const MaterialTable& mt = ctx.materials;
    const int self0 = b.gather(ctx.grid, run, p.position.data());
    const int n = b.padTo(kPairLoopPadding, kPaddingOffset * k.h);
    const float* __restrict bx = b.x.data();
    const float* __restrict by = b.y.data();
    const BoundarySamples* walls = ctx.boundaries && !ctx.boundaries->empty() ? ctx.boundaries : nullptr;
    const float inverseH = k.inverseH, tiny = k.tiny;
    for (int a = run.begin; a < run.end; ++a) {
        const int ci = self0 + (a - run.begin);
        const float xi = bx[ci], yi = by[ci];
        float rho = 0.0f, sx = 0.0f, sy = 0.0f;
        for (int c = 0; c < n; ++c) {
            const float dx = bx[c] - xi, dy = by[c] - yi;
            const float r = std::sqrt(dx * dx + dy * dy);
            const float u = maxOf(1.0f - r * inverseH, 0.0f);
            const float perLength = u / maxOf(r, tiny);  // the self slot has dx = dy = 0
            rho += u * u;
            sx += perLength * dx;
            sy += perLength * dy;
        }
        rho -= 1.0f;  // the self slot's (1 - 0)^2
        // sum_k |grad_k C_i|^2 over the particles that move: i's own |sum u n|^2 and each neighbour's u^2.
        float moving = rho;
        if (walls) {
            for (int q = walls->start[a]; q < walls->start[a + 1]; ++q) {
                const BoundarySample& w = walls->samples[q];
                const BoundaryKernel::Weights kw = ctx.boundaryKernel->at(surfaceDistance(w, xi, yi));
                // The virtual particles lie behind the surface: their sum of u n_ib is -push along the normal.
                rho += kw.density;
                sx -= kw.push * w.normal.x;
                sy -= kw.push * w.normal.y;
            }
        }
        const MaterialId m = p.material[a];
        const float inverseRho0 = 1.0f / mt.restDensity[m];
        const float constraint = rho * inverseRho0 - 1.0f;
        const float denominator = (sx * sx + sy * sy + moving) * inverseRho0;
        float lambda = -constraint / (denominator + k.relaxation);
        // Tension keeps the material's share of it; an object's particles never pull (its springs hold it).
        if (lambda > 0.0f) lambda *= p.object[a] >= 0 ? 0.0f : mt.cohesion[m];
        lambdaOut[a] = lambda;
    }
}

// s~ of a pair with kernel weight u: -k (u^2 / W(dq))^kN. kN is a template argument so that the pair
// loop holds exactly kN - 1 multiplications: a loop over a run-time exponent made the correction phase
// 2.5x slower, and computing every power up to 16 by squaring underflowed to denormals.
template <int kN>
inline float artificialPressure(float u, const Constants& k) {
    const float t = u * u * k.corrInverseWq;
    float power = t;
    for (int e = 1; e < kN; ++e) power *= t;
    return -k.corrK * power;
}

// (b): the correction of every particle of one cell, and the pushes of its walls.
template <bool kUniformMass, int kN>
FLUID_PAIR_LOOPS void deltaCell(PassContext& ctx, const Constants& k, PositionBasedWorker& s, const CellRun& run,
               const float* __restrict lambdaIn, Vec2* __restrict deltaOut) {
    CellBuffer& b = s.cell;
    const ParticleStore& p = ctx.particles;
    const MaterialTable& mt = ctx.materials;
    const int self0 = b.gather(ctx.grid, run, p.position.data());
    const int real = b.count;
    const int n = b.padTo(kPairLoopPadding, kPaddingOffset * k.h);
    const std::size_t un = static_cast<std::size_t>(n);
    ensureSize(s.lambda, un);
    for (int c = 0; c < real; ++c) s.lambda[c] = lambdaIn[b.index[c]];
    for (int c = real; c < n; ++c) s.lambda[c] = 0.0f;
    if (!kUniformMass) {
        ensureSize(s.mass, un);
        for (int c = 0; c < real; ++c) s.mass[c] = mt.mass[p.material[b.index[c]]];
        for (int c = real; c < n; ++c) s.mass[c] = 1.0f;  // dummies: any positive mass
    }
    const float* __restrict bx = b.x.data();
    const float* __restrict by = b.y.data();
    const float* __restrict lam = s.lambda.data();
    const float* __restrict ms = kUniformMass ? nullptr : s.mass.data();
    BoundarySamples* walls = ctx.boundaries && !ctx.boundaries->empty() ? ctx.boundaries : nullptr;
    const float inverseH = k.inverseH, tiny = k.tiny, halfH = 0.5f * k.h;
    for (int a = run.begin; a < run.end; ++a) {
        const int ci = self0 + (a - run.begin);
        const float xi = bx[ci], yi = by[ci], lambdaI = lam[ci];
        const float massI = kUniformMass ? 0.0f : ms[ci];
        float dx0 = 0.0f, dy0 = 0.0f, close = 0.0f;
        for (int c = 0; c < n; ++c) {
            const float dx = bx[c] - xi, dy = by[c] - yi;
            const float r = std::sqrt(dx * dx + dy * dy);
            const float u = maxOf(1.0f - r * inverseH, 0.0f);
            float strength = lambdaI + lam[c];
            if (kN > 0) strength += artificialPressure<kN>(u, k);
            if (!kUniformMass) strength *= 2.0f * ms[c] / (massI + ms[c]);
            const float perLength = strength * u / maxOf(r, tiny);  // the self slot has dx = dy = 0
            dx0 += perLength * dx;
            dy0 += perLength * dy;
            close += r < tiny ? 1.0f : 0.0f;
        }
        float ddx = halfH * dx0, ddy = halfH * dy0;
        if (walls) {
            const float massA = mt.mass[p.material[a]];
            for (int q = walls->start[a]; q < walls->start[a + 1]; ++q) {
                BoundarySample& w = walls->samples[q];
                const BoundaryKernel::Weights kw = ctx.boundaryKernel->at(surfaceDistance(w, xi, yi));
                const float push = maxOf(-halfH * lambdaI * kw.push, 0.0f);
                ddx += push * w.normal.x;
                ddy += push * w.normal.y;
                recordPush(w, push, massA, ctx.dt);
            }
        }
        if (close > 1.5f) {
            // Rare: besides its own slot, a candidate sits on this particle; move apart along a fixed direction.
            for (int c = 0; c < real; ++c) {
                if (c == ci) continue;
                const float dx = bx[c] - xi, dy = by[c] - yi;
                if (std::sqrt(dx * dx + dy * dy) >= tiny) continue;
                const Vec2 dir = coincidentPairDirection(p.slot[a], p.slot[b.index[c]]);
                ddx -= k.coincidentPush * dir.x;
                ddy -= k.coincidentPush * dir.y;
            }
        }
        deltaOut[a] = Vec2{ddx, ddy};
    }
}

// XSPH of one cell: new velocities from the old ones of the 3x3 block.
template <bool kUniformMass>
FLUID_PAIR_LOOPS void xsphCell(PassContext& ctx, float c0, PositionBasedWorker& s, const CellRun& run,
                               Vec2* __restrict out) {
    CellBuffer& b = s.cell;
    const ParticleStore& p = ctx.particles;
    const MaterialTable& mt = ctx.materials;
    const int self0 = b.gather(ctx.grid, run, p.position.data());
    const int real = b.count;
    const int n = b.padTo(kPairLoopPadding, kPaddingOffset * ctx.radius);
    const std::size_t un = static_cast<std::size_t>(n);
    ensureSize(s.vx, un);
    ensureSize(s.vy, un);
    for (int c = 0; c < real; ++c) {
        const Vec2 v = p.velocity[b.index[c]];
        s.vx[c] = v.x;
        s.vy[c] = v.y;
    }
    for (int c = real; c < n; ++c) s.vx[c] = s.vy[c] = 0.0f;
    if (!kUniformMass) {
        ensureSize(s.mass, un);
        for (int c = 0; c < real; ++c) s.mass[c] = mt.mass[p.material[b.index[c]]];
        for (int c = real; c < n; ++c) s.mass[c] = 1.0f;
    }
    const float* __restrict bx = b.x.data();
    const float* __restrict by = b.y.data();
    const float* __restrict vx = s.vx.data();
    const float* __restrict vy = s.vy.data();
    const float* __restrict ms = kUniformMass ? nullptr : s.mass.data();
    const float inverseH = 1.0f / ctx.radius;
    for (int a = run.begin; a < run.end; ++a) {
        const int ci = self0 + (a - run.begin);
        const float xi = bx[ci], yi = by[ci], vxi = vx[ci], vyi = vy[ci];
        const float massI = kUniformMass ? 0.0f : ms[ci];
        float ax = 0.0f, ay = 0.0f;
        for (int c = 0; c < n; ++c) {
            const float dx = bx[c] - xi, dy = by[c] - yi;
            const float u = maxOf(1.0f - std::sqrt(dx * dx + dy * dy) * inverseH, 0.0f);
            float weight = u * u;  // the self slot adds weight 1 times v_i - v_i = 0
            if (!kUniformMass) weight *= 2.0f * ms[c] / (massI + ms[c]);
            ax += weight * (vx[c] - vxi);
            ay += weight * (vy[c] - vyi);
        }
        const float share = c0 / mt.restDensity[p.material[a]];
        out[a] = Vec2{vxi + share * ax, vyi + share * ay};
    }
}

// deltaCell for each mass case and exponent (0 = no artificial pressure).
using DeltaCellFn = void (*)(PassContext&, const Constants&, PositionBasedWorker&, const CellRun&, const float*, Vec2*);
constexpr int kMaxExponent = 16;

template <bool kUniformMass, std::size_t... kN>
constexpr std::array<DeltaCellFn, sizeof...(kN)> deltaCellTable(std::index_sequence<kN...>) {
    return {{&deltaCell<kUniformMass, static_cast<int>(kN)>...}};
}

DeltaCellFn chooseDeltaCell(bool uniformMass, int exponent) {
    static constexpr auto uniform = deltaCellTable<true>(std::make_index_sequence<kMaxExponent + 1>{});
    static constexpr auto mixed = deltaCellTable<false>(std::make_index_sequence<kMaxExponent + 1>{});
    return uniformMass ? uniform[static_cast<std::size_t>(exponent)] : mixed[static_cast<std::size_t>(exponent)];
}

}  // namespace

void relaxPositionBased(PassContext& ctx, PositionBasedScratch& s) {
    ParticleStore& p = ctx.particles;
    const std::size_t n = static_cast<std::size_t>(p.size());
    s.lambda.resize(n);
    s.delta.resize(n);
    const Constants k = constantsOf(ctx);
    const DeltaCellFn deltaFn = chooseDeltaCell(ctx.materials.uniformMass(), k.corrK > 0.0f ? k.corrN : 0);
    float* lambda = s.lambda.data();
    Vec2* delta = s.delta.data();
    for (int iteration = 0; iteration < ctx.def.solver.positionBased.iterations; ++iteration) {
        forEachCellRun(*ctx.tasks, ctx.grid, [&](const CellRun& run, int worker) {
            lambdaCell(ctx, k, s.workers[static_cast<std::size_t>(worker)], run, lambda);
        });
        forEachCellRun(*ctx.tasks, ctx.grid, [&](const CellRun& run, int worker) {
            deltaFn(ctx, k, s.workers[static_cast<std::size_t>(worker)], run, lambda, delta);
        });
        forEachParticleRange(*ctx.tasks, p.size(), [&](int begin, int end) {
            for (int i = begin; i < end; ++i) p.position[i] = p.position[i] + delta[i];
        });
    }
}

void applyXsphViscosity(PassContext& ctx, PositionBasedScratch& s) {
    ParticleStore& p = ctx.particles;
    s.velocity.resize(static_cast<std::size_t>(p.size()));
    const float c = ctx.def.solver.positionBased.xsphViscosity;
    const bool uniform = ctx.materials.uniformMass();
    Vec2* out = s.velocity.data();
    forEachCellRun(*ctx.tasks, ctx.grid, [&](const CellRun& run, int worker) {
        PositionBasedWorker& ws = s.workers[static_cast<std::size_t>(worker)];
        if (uniform) xsphCell<true>(ctx, c, ws, run, out);
        else xsphCell<false>(ctx, c, ws, run, out);
    });
    forEachParticleRange(*ctx.tasks, p.size(), [&](int begin, int end) {
        for (int i = begin; i < end; ++i) p.velocity[i] = out[i];
    });
}

}  // namespace fluid
