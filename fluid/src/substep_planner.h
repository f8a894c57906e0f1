// Chooses how many substeps a frame needs and the stiffness each material uses in them.
//
// Two limits (docs/solver.md derives both):
//  - motion: no particle moves more than SolverDef::maxMoveFraction * h per substep;
//  - stiffness: kappa = (1 + nr) k dt^2 / h stays below SolverDef::stabilityLimit. With automatic
//    stiffness, k is the value that keeps the deepest column's mean compression at the target:
//    k = C g D / (R e h) (C from the lattice sums, D the measured depth, R sweeps, e the target),
//    so a resting pool with no speed still gets the substeps its depth needs. Position Based Fluids
//    (PressureMethod::positionBased) has no stiffness: this limit does not apply (no cap either).
#pragma once

#include <cstdint>
#include <vector>

#include "fluid/math.h"
#include "fluid/world_def.h"

namespace fluid {

class MaterialTable;
class ParticleStore;

/// What the planner chose for one frame.
struct SubstepPlan {
    int substeps = 1;
    float dt = 0.0f;             ///< substep length [s]
    float depth = 0.0f;          ///< deepest fluid column [m]
    float autoStiffness = 0.0f;  ///< k for materials with stiffness 0 [m/s^2]; infinity = the stability cap
    float maxStiffness = 0.0f;   ///< stability cap on (1 + nr) k at this dt [m/s^2]
    float maxSpringStiffness = 0.0f;  ///< stability cap on a spring's k_spring at this dt [1/s^2]
};

class SubstepPlanner {
public:
    /// fastestParticleSpeed: the fastest particle [m/s]; fastestSolidSpeed: the fastest solid surface
    /// near the fluid (0 without solids near) [m/s]; springStiffness: the stiffest spring or
    /// viscoelastic material [1/s^2].
    SubstepPlan plan(const SolverDef& solver, const ParticleStore& particles, const MaterialTable& materials,
                     Vec2 gravity, float spacing, float radius, float compressionConstant, float frameDt,
                     float fastestParticleSpeed, float fastestSolidSpeed, float springStiffness);

private:
    /// Head of the deepest column: particles binned across gravity in bins one spacing wide, the
    /// fullest window of five bins' count times the area per particle, over the window width [m]. Bins wrap (hashing) so that a
    /// far-flung particle needs no huge table; a wrap can only overestimate the depth.
    float measureDepth(const ParticleStore& particles, Vec2 down, float spacing, float radius);
    /// The speed that all but kFastShare of the particles stay below (to within 1/kSpeedBins of the
    /// fastest), from a histogram: the bulk of the flow, without a few splashing or jittering particles.
    float bulkSpeed(const ParticleStore& particles, float fastest);

    static constexpr int kSpeedBins = 256;
    std::uint32_t speedBins_[kSpeedBins] = {};

    std::vector<std::uint32_t> bins_;
};

}  // namespace fluid
