// The seam between the fluid and a rigid-body engine: World::step calls these hooks every substep,
// so a collider (the Box2D coupling in coupling/, or a game's own) can reflect particles off its
// solids after the relaxation pass and advance its bodies in lockstep with the fluid's substeps.
#pragma once

#include <cstdint>
#include <vector>

#include "fluid/material_def.h"
#include "fluid/math.h"

namespace fluid {

class World;

/// A solid surface within reach of a particle during one substep. The relaxation treats the solid as
/// fluid at rest (virtual particles on a lattice behind its surface): the surface adds to the
/// particle's density and pushes it away with the particle's own pressure, so a wall or a body
/// carries pressure the way the fluid does (Archimedes holds) instead of leaving the particles next
/// to it short of neighbours.
struct BoundarySample {
    int particle = 0;          ///< particle index in this substep
    Vec2 normal;               ///< unit normal pointing out of the solid, into the fluid [-]
    float distance = 0.0f;     ///< particle centre to the solid's surface when sampled [m]
    Vec2 anchor;               ///< particle position when sampled [m] (later distances follow its motion)
    int solid = -1;            ///< the collider's tag (e.g. its body slot); -1 = a container wall
    Vec2 impulse;              ///< impulse the surface gave the particle in the relaxation [N s]
    Vec2 surfaceVelocity;      ///< velocity of the solid's surface at the particle [m/s]
    float friction = 0.0f;     ///< Coulomb coefficient of this particle against this surface [-]
    float push = 0.0f;         ///< normal displacement the surface gave the particle this substep [m]
};

/// Mutable access to the particles during one substep, for a collider. Indices are valid only within
/// the substep (the grid reorders particles at every substep).
class SubstepAccess {
public:
    /// Number of particles.
    int count() const;
    /// Substep length [s], interaction radius h [m], particle spacing [m]; a particle's collision
    /// radius is half a spacing.
    float dt() const;
    float interactionRadius() const;
    float spacing() const;
    /// Positions after relaxation [m]; a collider moves them out of solids.
    Vec2* positions();
    /// Positions at the start of the substep [m]; velocity = (position - previous) / dt.
    Vec2* previous();
    /// Material of each particle.
    const MaterialId* materials() const;
    /// Particle mass of a material [kg].
    float mass(MaterialId m) const;
    /// The material's definition (friction, restitution, stickiness, collision filter).
    const MaterialDef& material(MaterialId m) const;
    /// Appends the indices of particles that may lie in the box (cells overlapping it, grown by h for
    /// the relaxation's displacements); the caller tests the positions.
    void particlesNear(const Aabb& box, std::vector<int>& out) const;
    /// Local bounds of all particles [m].
    Aabb bounds() const;
    /// Distance from a solid surface beyond which it no longer affects a particle [m].
    float boundaryReach() const;
    /// Adds a solid surface near a particle (see BoundarySample); only during sampleBoundaries.
    void addBoundarySample(int particle, Vec2 normal, float distance, int solid, Vec2 surfaceVelocity,
                           float friction);
    /// Asks for particle i to be destroyed at the end of this substep (a collider's policy for
    /// particles found deep inside a solid, where no push-out would give them room).
    void destroyLater(int particle);
    /// The samples of this substep, with the impulses the relaxation accumulated in them.
    const std::vector<BoundarySample>& boundarySamples() const;

    /// Access to world during a substep of length dt [s] (made by World::step).
    explicit SubstepAccess(World& world, float dt) : world_(world), dt_(dt) {}

private:
    World& world_;
    float dt_;
};

/// Callbacks World::step makes when given a SolidHooks.
class SolidHooks {
public:
    virtual ~SolidHooks() = default;
    /// Asked once per step: do any solids overlap the box the fluid can reach this frame (its bounds
    /// grown by the fastest particle's travel and h)? If not, the solid passes are
    /// skipped for the whole step (the profile shows it) and only advance() is called per substep.
    virtual bool hasSolidsNear(const Aabb& fluidBounds) = 0;
    /// Fastest surface speed of a solid near the fluid [m/s]; the substep planner keeps it below the
    /// motion limit like a particle's speed, so a fast body cannot skip over particles.
    virtual float fastestSolidSpeed() = 0;
    /// Before the relaxation of each substep: add a BoundarySample for every particle within
    /// boundaryReach() of a solid surface.
    virtual void sampleBoundaries(SubstepAccess& access) = 0;
    /// Pass "solids", after relaxation: reflect particles off solids, accumulate impulses.
    virtual void collide(SubstepAccess& access) = 0;
    /// After the velocity pass of each substep: apply the accumulated impulses and advance the solids
    /// by dt [s].
    virtual void advance(SubstepAccess& access, float dt) = 0;
    /// After the last substep: final positional clean-up (no particle left inside a solid).
    virtual void finishStep(SubstepAccess& access) = 0;
};

}  // namespace fluid
