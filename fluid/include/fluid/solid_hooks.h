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

/// A piece of a solid's area, for the coarse projection (SolverDef::coarseProjection): the projection
/// takes it out of the space the fluid may fill, so that its long-range pressure flows around solids
/// (no flux into them) and a body moving into the fluid compresses it.
struct SolidArea {
    Vec2 position;      ///< centre of the piece [m]
    float area = 0.0f;  ///< [m^2]
    int body = -1;      ///< index from SubstepAccess::addMovableBody; -1 = a solid that does not yield
                        ///< (static, kinematic): it takes up momentum, like a container wall
};

/// A body free to move, for the coarse projection: its motion and the projection's pressure are solved
/// together (Batty et al. 2007's coupled pressure solve, here with the body's outline pieces), so the
/// pressure that pushes the fluid a body displaces out of its way does not also throw the body back:
/// the body yields by its mass and the fluid by its own.
struct MovableBody {
    Vec2 centre;          ///< centre of mass [m]
    float mass = 0.0f;    ///< [kg]
    float inertia = 0.0f; ///< rotational inertia about the centre of mass [kg m^2]
    Vec2 velocity;               ///< of the centre of mass [m/s]: how it moves into the fluid
    float angularVelocity = 0.0f;  ///< [rad/s]
};

/// A piece of a movable body's outline, for the coarse projection: the projection returns the impulse
/// its pressure gives the piece, so a body floats by the whole pressure (the relaxation's share
/// arrives through the BoundarySamples).
struct SolidOutline {
    Vec2 position;        ///< a point on the surface [m]
    Vec2 normal;          ///< unit normal out of the solid [-]
    float length = 0.0f;  ///< surface length it stands for [m]
    int body = -1;        ///< index returned by SubstepAccess::addMovableBody
    Vec2 impulse;         ///< impulse of the projection's pressure on the piece this substep [N s]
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
    /// True when this substep's coarse projection takes solids (addSolidArea, addSolidOutline); a
    /// collider need not rasterize its solids otherwise.
    bool wantsSolidAreas() const;
    /// Adds a piece of a solid's area (see SolidArea); only during sampleBoundaries. Pieces a few per
    /// spacing^2 or finer keep the projection's view of a moving body smooth. A non-finite position or
    /// an area that is not positive and finite is ignored; a body index never returned counts as -1.
    void addSolidArea(Vec2 position, float area, int body);
    /// Adds a movable body (see MovableBody) and returns its index for addSolidOutline; only during
    /// sampleBoundaries. Mass and inertia must be positive and finite (else the body is left out: -1).
    /// velocity and angularVelocity: how the body moves this substep (its flux into the fluid).
    int addMovableBody(Vec2 centre, float mass, float inertia, Vec2 velocity = Vec2{}, float angularVelocity = 0.0f);
    /// Adds a piece of a movable body's outline (see SolidOutline); only during sampleBoundaries.
    /// Ignored for an unknown body, a non-finite position or normal, or a length not positive.
    void addSolidOutline(Vec2 position, Vec2 normal, float length, int body);
    /// The outline pieces of this substep, with the projection's impulses once it has run (from the
    /// solids pass on).
    const std::vector<SolidOutline>& solidOutlines() const;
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
