// The fluid world: particles of one or more materials stepped with Clavet et al. 2005's
// prediction-relaxation scheme (Algorithm 1) inside an optional static container.
//
// Particle indices: particles live in columns (positions(), velocities(), ...) indexed 0..count-1.
// Every step reorders the columns by grid cell (for cache locality), and destroying particles
// compacts them, so an index is valid only until the next step() or destroy call. For a particle you
// want to follow, keep its ParticleId (stable for its lifetime) and ask indexOf(id).
//
// Coordinates: every position the API takes or returns is a local float coordinate; origin() says
// where local (0, 0) lies in the caller's global (double) frame. Keep the fluid near the local origin
// (shiftOrigin moves it, like b2World::ShiftOrigin) and float precision stays that of a scene at zero.
//
// Errors: no exception leaves the API; calls that can fail return Status or Result with a message
// naming the bad field, and leave the world unchanged.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "fluid/debug_draw.h"
#include "fluid/material_def.h"
#include "fluid/object_def.h"
#include "fluid/math.h"
#include "fluid/profile.h"
#include "fluid/solid_hooks.h"
#include "fluid/status.h"
#include "fluid/world_def.h"

namespace fluid {

/// Stable handle of a particle: valid until the particle is destroyed (then indexOf returns -1).
struct ParticleId {
    std::uint32_t slot = 0xffffffffu;
    std::uint32_t generation = 0;
};

/// One particle to create.
struct ParticleDef {
    Vec2 position;             ///< local position [m]
    Vec2 velocity;             ///< [m/s]
    MaterialId material = 0;
    std::uint32_t color = 0;   ///< 0xAARRGGBB; 0 = the material's colour
    std::uint64_t userData = 0;
};

/// A lattice fill of a shape: particles on a triangular lattice with one site per spacing^2 of area
/// (rows 0.93 spacings apart, sites 1.07 spacings apart along a row, alternate rows shifted half a site).
struct FillDef {
    MaterialId material = 0;
    Vec2 velocity;             ///< initial velocity of every particle [m/s]
    std::uint32_t color = 0;   ///< 0 = the material's colour
};

/// A nozzle that spawns a steady stream: rows of particles across its width, one row each time the
/// stream has advanced by one spacing, so the jet leaves at the lattice density.
struct NozzleDef {
    Vec2 position;             ///< centre of the nozzle's mouth [m]
    Vec2 velocity{0.0f, -1.0f};///< exit velocity; the mouth is perpendicular to it [m/s], |v| > 0
    float width = 0.1f;        ///< mouth width [m], at least one spacing
    MaterialId material = 0;
    int maxParticles = 0;      ///< stop after spawning this many; 0 = never stop
    float startTime = 0.0f;    ///< world time it starts [s]
    float stopTime = 1e30f;    ///< world time it stops [s]
};

/// Handle of a nozzle.
using NozzleId = int;

class World {
public:
    /// Creates a world; fails (value null) with a message naming the bad field of def.
    static Result<std::unique_ptr<World>> create(const WorldDef& def);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    /// Adds a material; fails on non-finite or out-of-range fields.
    Result<MaterialId> createMaterial(const MaterialDef& def);
    /// Number of materials created so far.
    int materialCount() const;
    /// The definition a material was created with.
    const MaterialDef& material(MaterialId id) const;
    /// The density the material rests at (kernel sum; the lattice value unless given) [-]. Density
    /// errors are measured against it.
    float restDensity(MaterialId id) const;
    /// Clavet's rho0 in P = k (rho - rho0): restDensity plus the near-pressure offset [-].
    float pressureRestDensity(MaterialId id) const;
    /// Mass of one particle of the material: density * spacing^2 [kg].
    float particleMass(MaterialId id) const;

    /// Creates one particle.
    Result<ParticleId> createParticle(const ParticleDef& def);
    /// Fills an axis-aligned box; returns the number of particles created.
    Result<int> fillBox(const Aabb& box, const FillDef& def);
    /// Fills a circle of centre and radius [m]; returns the number of particles created.
    Result<int> fillCircle(Vec2 center, float radius, const FillDef& def);
    /// Fills a convex polygon (counter-clockwise or clockwise, at least 3 vertices).
    Result<int> fillPolygon(const Vec2* vertices, int vertexCount, const FillDef& def);
    /// Destroys one particle; the columns are compacted at once (indices change).
    Status destroyParticle(ParticleId id);
    /// Destroys every particle whose position lies inside the box; returns how many.
    int destroyParticlesInBox(const Aabb& box);

    /// Creates an elastic or plastic object filling a box, a circle or a convex polygon (see ObjectDef):
    /// fails on bad fields, or when the shape holds fewer than 3 particles.
    Result<ObjectId> createObjectBox(const Aabb& box, const ObjectDef& def);
    Result<ObjectId> createObjectCircle(Vec2 center, float radius, const ObjectDef& def);
    Result<ObjectId> createObjectPolygon(const Vec2* vertices, int vertexCount, const ObjectDef& def);
    /// Particle count, spring count, centre of mass and velocity of an object.
    Result<ObjectInfo> objectInfo(ObjectId id) const;
    /// Destroys an object with its particles and springs.
    Status destroyObject(ObjectId id);
    /// Column of object ids (-1 for particles of no object).
    const ObjectId* objects() const;
    /// Number of springs (object springs and viscoelastic springs).
    int springCount() const;
    /// Initial positions of an object's particles at creation, by handle, for shape-recovery measures:
    /// fills ids and restPositions with the object's particles that still exist.
    Status objectRestShape(ObjectId id, std::vector<ParticleId>& ids, std::vector<Vec2>& restPositions) const;

    /// Adds a nozzle (see NozzleDef).
    Result<NozzleId> createNozzle(const NozzleDef& def);
    /// Removes a nozzle; its particles stay.
    Status destroyNozzle(NozzleId id);

    /// Advances the world by dt seconds (a game frame; it is split into substeps, see SolverDef).
    /// With hooks, solids collide with the particles after each substep's relaxation and are advanced
    /// after each substep (see SolidHooks; the Box2D coupling uses this). Fails without changing
    /// anything on a non-finite or non-positive dt; reports an error if the state became non-finite.
    Status step(float dt, SolidHooks* hooks = nullptr);
    /// The substep count step(dt, hooks) would choose now (0 when there is nothing to simulate, or dt
    /// is not finite and positive). Asks hooks->hasSolidsNear, like step. For a collider that steps
    /// several fluid worlds in lockstep with one rigid-body world (CoupledWorld::addFluidWorld).
    int planSubsteps(float dt, SolidHooks* hooks = nullptr);
    /// step() with the substep count forced to `substeps` in [1, 1000000] instead of planned (as
    /// SolverDef::substeps does); the stiffness caps follow the forced substep length dt / substeps.
    Status stepWithSubsteps(float dt, int substeps, SolidHooks* hooks = nullptr);

    /// Replaces the gravity acceleration [m/s^2] (the Box2D coupling copies the b2World's).
    Status setGravity(Vec2 gravity);

    /// Number of particles.
    int particleCount() const;
    /// Column of local positions [m], particleCount() long, valid until the next step or destroy.
    const Vec2* positions() const;
    /// Column of velocities [m/s].
    const Vec2* velocities() const;
    /// Column of material ids.
    const MaterialId* materials() const;
    /// Column of colours (0xAARRGGBB).
    const std::uint32_t* colors() const;
    /// Column of user data.
    const std::uint64_t* userData() const;
    /// Current index of a particle, or -1 if it was destroyed.
    int indexOf(ParticleId id) const;
    /// Handle of the particle at an index.
    ParticleId idAt(int index) const;
    /// Sets the velocity of a particle at an index [m/s] (e.g. for tests and tools).
    Status setVelocity(int index, Vec2 velocity);

    /// Clavet's kernel density rho_i = sum_j (1 - r_ij/h)^2 of every particle at the current
    /// positions (a query with its own neighbour search; allocates, not for the step loop) [-].
    void computeDensities(std::vector<float>& out) const;
    /// The pressure the relaxation applies to every particle at the current positions: Clavet's
    /// P + PNear = k (rho - rho0) + kNear rhoNear, with the stiffness of the last step [m/s^2].
    void computePressures(std::vector<float>& out) const;

    /// Elastic energy stored in the springs at the current positions, per metre of depth [J/m]:
    /// sum mu k_eff (r - L)^2 / 2, mu the pair's reduced mass. Kinetic plus gravitational plus this is
    /// the mechanical energy a stress test watches. (The fluid's compression has no such potential to
    /// add: its stiffness is re-chosen every step from the fluid's depth.) A query, O(springs).
    double computeSpringEnergy() const;

    /// Hands particles, springs and the container to a renderer (see fluid/debug_draw.h); flags pick
    /// what (DebugDrawFlags). Contacts need the coupling (CoupledWorld::debugDraw).
    void debugDraw(DebugDraw& draw, std::uint32_t flags = kDrawAll) const;

    /// Profile of the last step.
    const StepProfile& profile() const;
    /// Simulated time so far [s].
    double time() const;
    /// The definition the world was created with.
    const WorldDef& def() const;
    /// Particle spacing [m] and interaction radius h [m].
    float spacing() const;
    float interactionRadius() const;
    /// Local axis-aligned bounds of all particles (empty box at 0 when there are none).
    Aabb bounds() const;

    /// Where local (0, 0) lies in the global frame [m].
    Vec2d origin() const;
    /// Moves the local origin to newOrigin (given in current local coordinates): every position, the
    /// container and the nozzles are re-expressed relative to it, like b2World::ShiftOrigin.
    void shiftOrigin(Vec2 newOrigin);
    /// Converts a global position to local coordinates and back [m].
    Vec2 toLocal(Vec2d global) const;
    Vec2d toGlobal(Vec2 local) const;

    /// The internal state; for the library's own modules.
    struct Impl;
    Impl& impl() { return *impl_; }
    const Impl& impl() const { return *impl_; }

private:
    explicit World(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace fluid
