// Definition of a fluid world: particle spacing, gravity, the optional static container, and the
// substep and relaxation settings of the solver. Every field has SI units and a default.
#pragma once

#include "fluid/math.h"
#include "fluid/position_based_def.h"

namespace fluid {

class TaskSystem;

/// Factor between particle spacing and the default interaction radius h: 2.5 gives 18 neighbours per
/// particle on the rest lattice.
inline constexpr float kDefaultRadiusFactor = 2.5f;

/// A static axis-aligned box of walls that holds the fluid in scenes without Box2D.
struct ContainerDef {
    bool enabled = false;  ///< no container when false (the pass is skipped)
    Aabb box;              ///< inner faces of the walls [m]
    float friction = 0.5f; ///< Coulomb friction coefficient of the walls [-]
};

/// How the relaxation pass makes the fluid keep its rest density (docs/solver.md compares them).
enum class PressureMethod : int {
    /// Clavet et al. 2005 §4: P = k (rho - rho0), one Gauss-Seidel sweep per relaxation iteration.
    doubleDensity,
    // (Pressure with memory, an integral of the density error, was built and measured unstable:
    // docs/solver.md. SolverDef::coarseProjection is the long-range pressure that works.)
    /// Position Based Fluids (Macklin & Mueller 2013): a density constraint per particle solved by
    /// Jacobi iterations (SolverDef::positionBased). No stiffness: stiffness, targetDensityError,
    /// stiffnessScale, stabilityLimit and relaxationIterations do not apply; adaptive substeps come
    /// from motion and springs only.
    positionBased,
};

/// How step(dt) splits a frame into substeps and how hard each substep relaxes.
struct SolverDef {
    /// Which pressure scheme the relaxation uses.
    PressureMethod pressureMethod = PressureMethod::doubleDensity;
    /// Coarse-grid density projection after the relaxation in every substep: the fluid's compression
    /// on a grid of cells 2 h wide is removed by one Poisson solve, so a deep pool carries its weight
    /// without compressing. The automatic stiffness (hence the substeps) then only has to stop the
    /// bulk of the flow (all but its fastest 1%), a column of its stagnation head v^2 / 2g instead of
    /// the fluid's depth: a pool at rest takes one or two substeps (docs/solver.md, "Coarse-grid projection"). Off = Clavet alone.
    /// A substep whose grid would exceed max(65536, 4 x particles) cells (fluid spread very wide)
    /// skips the projection. Solids a SolidHooks collider reports (the Box2D coupling does) take no
    /// fluid and pass no flux; movable bodies feel the projection's pressure on their outline, solved
    /// together with their motion. Off by default: under it floating boxes miss Archimedes and a
    /// resting pool keeps a small jitter (docs/solver.md, "Why it stays off by default").
    bool coarseProjection = false;
    /// Substeps per step: 0 = adaptive (from the fastest particle and the stiffness), else fixed.
    int substeps = 0;
    /// Upper bound of adaptive substeps per step, so a frame's cost is bounded [-].
    int maxSubsteps = 48;
    /// Double-density-relaxation sweeps per substep (Gauss-Seidel sweeps of Clavet §4) [-].
    int relaxationIterations = 1;
    /// Mean compression |rho/rho0 - 1| that automatic stiffness aims at in the deepest column [-].
    float targetDensityError = 0.01f;
    /// Factor on the automatic stiffness (materials with their own stiffness keep it); > 1 compresses
    /// less and, adaptive, takes more substeps; the stability limit still caps it [-].
    float stiffnessScale = 1.0f;
    /// Largest dimensionless stiffness kappa = k dt^2 / h per substep; substeps are added (adaptive)
    /// or the stiffness is capped (fixed substeps, or at maxSubsteps) to stay below it [-].
    float stabilityLimit = 0.08f;
    /// Largest distance a particle may move in one substep, as a fraction of h (adaptive mode) [-].
    float maxMoveFraction = 0.25f;
    /// Settings of PressureMethod::positionBased (ignored by the other methods).
    PositionBasedDef positionBased;
};

/// What happens when a creation would take the world past WorldDef::maxParticles.
enum class ParticleLimitPolicy : int {
    refuse,         ///< createParticle fails; fills, nozzles and emitters create only what fits
    destroyOldest,  ///< the oldest particles are destroyed to make room (DestructionReason::limit)
};

/// Everything needed to create a World.
struct WorldDef {
    /// Rest distance between neighbouring particles [m]; sets particle mass and the kernel radius.
    float particleSpacing = 0.02f;
    /// Interaction radius h [m]; 0 = kDefaultRadiusFactor * particleSpacing.
    float interactionRadius = 0.0f;
    /// Gravity acceleration [m/s^2].
    Vec2 gravity{0.0f, -9.81f};
    /// Where the world's local (0, 0) lies in the caller's global frame [m]. All positions the API
    /// takes and returns are local floats; see World::shiftOrigin.
    Vec2d origin;
    ContainerDef container;
    SolverDef solver;
    /// Threads that step() uses, the caller's included: 1 runs every pass on the calling thread, more
    /// makes the world start its own ThreadPool of that size. Results are bit-identical for every
    /// count. Ignored when taskSystem is set. [1, 256]
    int threads = 1;
    /// The game's own job system (fluid/task_system.h), used instead of a pool of the world's own;
    /// not owned, must outlive the world. nullptr = use `threads`.
    TaskSystem* taskSystem = nullptr;
    /// Most particles the world holds; 0 = no limit. See limitPolicy. [0, 2^31)
    int maxParticles = 0;
    /// What creation does once maxParticles is reached.
    ParticleLimitPolicy limitPolicy = ParticleLimitPolicy::refuse;
};

}  // namespace fluid
