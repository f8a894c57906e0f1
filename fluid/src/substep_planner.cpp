// Substep count and per-step stiffness from the fluid's speed and depth; see substep_planner.h.
#include "substep_planner.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "material_table.h"
#include "particle_store.h"

namespace fluid {
namespace {
// Least gravity automatic stiffness assumes, so that a zero- or low-gravity fluid is as stiff as the
// same fluid on Earth rather than arbitrarily soft (its splashes still compress it) [m/s^2].
constexpr float kReferenceGravity = 9.81f;
// Shallowest column the automatic stiffness assumes, in interaction radii: thin films and splashes
// still need enough stiffness to keep their particles apart.
constexpr float kMinDepthInRadii = 4.0f;
// Share of the particles allowed to move faster than the bulk speed that sets the stiffness under the
// coarse projection. Measured (projection on, 2 threads): the fastest particle of a resting 50k pool
// jitters at 0.2 m/s and asked for 2 substeps (10.5 ms per frame) where 1 holds it at 0.53% density
// error; with the fastest 1% left out, dam_break's front stays within 5.1% (20k) and 7.1% (50k)
// of the experiment (8.8% and 6.0% with the fastest particle), 5% left out 3.1% and 9.1%.
constexpr double kFastShare = 0.01;
// Springs per particle assumed for the stability limit: the 18 rest-lattice neighbours within h at the
// default radius, rounded up (a compressed object or goo has more), and the largest summed spring
// stiffness dt^2 sum k one Gauss-Seidel pass over them takes stably.
constexpr double kSpringsPerParticle = 20.0;
constexpr double kSpringLimit = 0.5;
}  // namespace

float SubstepPlanner::measureDepth(const ParticleStore& particles, Vec2 down, float spacing, float radius) {
    (void)radius;
    const int n = particles.size();
    std::size_t binCount = 1024;
    while (binCount < static_cast<std::size_t>(n) / 8) binCount <<= 1;
    bins_.assign(binCount, 0);
    const Vec2 across{-down.y, down.x};
    const float inverseWidth = 1.0f / spacing;
    for (int i = 0; i < n; ++i) {
        const float c = std::floor(dot(particles.position[static_cast<std::size_t>(i)], across) * inverseWidth);
        ++bins_[static_cast<std::size_t>(static_cast<std::int64_t>(c)) & (binCount - 1)];
    }
    // Fullest window of kWindow bins: one bin per lattice column, averaged so a disordered fluid's
    // column-to-column scatter does not read as depth.
    constexpr std::size_t kWindow = 5;
    std::uint32_t window = 0, fullest = 0;
    for (std::size_t b = 0; b < binCount + kWindow; ++b) {
        window += bins_[b & (binCount - 1)];
        if (b >= kWindow) window -= bins_[(b - kWindow) & (binCount - 1)];
        fullest = std::max(fullest, window);
    }
    return static_cast<float>(fullest) * spacing / static_cast<float>(kWindow);
}

float SubstepPlanner::bulkSpeed(const ParticleStore& particles, float fastest) {
    const int n = particles.size();
    if (n == 0 || !(fastest > 0.0f) || !std::isfinite(fastest)) return fastest;
    std::fill(std::begin(speedBins_), std::end(speedBins_), 0u);
    const float scale = static_cast<float>(kSpeedBins) / fastest;
    for (const Vec2& v : particles.velocity) {
        const int b = static_cast<int>(std::sqrt(dot(v, v)) * scale);
        ++speedBins_[std::clamp(b, 0, kSpeedBins - 1)];
    }
    const auto allowed = static_cast<std::uint32_t>(kFastShare * n);
    std::uint32_t above = 0;
    for (int b = kSpeedBins - 1; b > 0; --b) {
        above += speedBins_[b];
        if (above > allowed) return static_cast<float>(b + 1) / scale;
    }
    return 1.0f / scale;
}

SubstepPlan SubstepPlanner::plan(const SolverDef& solver, const ParticleStore& particles,
                                 const MaterialTable& materials, Vec2 gravity, float spacing, float radius,
                                 float compressionC, float frameDt, float fastestParticleSpeed,
                                 float fastestSolidSpeed, float springStiffness) {
    SubstepPlan p;
    const float fastestSpeed = std::max(fastestParticleSpeed, fastestSolidSpeed);
    const bool stiffnessLimited = solver.pressureMethod != PressureMethod::positionBased;
    const float g = length(gravity);
    const Vec2 down = g > 1e-6f ? (1.0f / g) * gravity : Vec2{0.0f, -1.0f};
    p.depth = measureDepth(particles, down, spacing, radius);

    const float gEffective = std::max(g, kReferenceGravity);
    // With the coarse projection carrying the fluid's weight, the relaxation only has to stop moving
    // fluid: the column it must hold is the stagnation head v^2 / 2g of the flow's bulk speed (or of
    // the fastest solid near it, which the fluid must stop too), not the depth; that sets the
    // substeps, and the stiffness is then the stiffest they take stably.
    const float bulk = solver.coarseProjection
                           ? std::max(bulkSpeed(particles, fastestSpeed), fastestSolidSpeed)
                           : fastestSpeed;
    const float head = 0.5f * bulk * bulk / gEffective;
    const float depthForStiffness =
        solver.coarseProjection ? std::min(p.depth, head) : std::max(p.depth, kMinDepthInRadii * radius);
    p.autoStiffness = solver.stiffnessScale * compressionC * gEffective * depthForStiffness /
                      (static_cast<float>(solver.relaxationIterations) * solver.targetDensityError * radius);

    if (solver.substeps > 0) {
        p.substeps = solver.substeps;
    } else {
        const double bySpeed = std::ceil(double(fastestSpeed) * frameDt / (solver.maxMoveFraction * radius));
        // Position Based Fluids has no stiffness to keep stable.
        const float requested = stiffnessLimited ? materials.largestRequestedStiffness(p.autoStiffness) : 0.0f;
        const double byStiffness =
            requested > 0.0f ? std::ceil(frameDt / std::sqrt(solver.stabilityLimit * radius / requested)) : 1.0;
        // Springs: a particle has about as many springs as lattice neighbours within h, swept in
        // sequence; their summed dt^2 k must stay below kSpringLimit.
        const double bySprings =
            springStiffness > 0.0f ? std::ceil(frameDt * std::sqrt(kSpringsPerParticle * springStiffness / kSpringLimit)) : 1.0;
        const double wanted = std::max({1.0, bySpeed, byStiffness, bySprings});
        p.substeps = static_cast<int>(std::min(wanted, double(solver.maxSubsteps)));
    }
    p.dt = frameDt / static_cast<float>(p.substeps);
    p.maxStiffness = stiffnessLimited ? solver.stabilityLimit * radius / (p.dt * p.dt) : std::numeric_limits<float>::max();
    p.maxSpringStiffness = static_cast<float>(kSpringLimit / (kSpringsPerParticle * double(p.dt) * p.dt));
    if (solver.coarseProjection) p.autoStiffness = std::numeric_limits<float>::infinity();
    return p;
}

}  // namespace fluid
