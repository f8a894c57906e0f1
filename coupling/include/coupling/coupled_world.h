// A fluid world attached to a user-owned Box2D 2.4 b2World and stepped together with it: bodies
// reflect particles, particles push bodies (see coupled_world.cpp for the step order).
//
// The game keeps owning its b2World, its bodies, its listeners and user data: the coupling takes none
// of Box2D's single slots (destruction listener, contact listener, user data) and keeps no pointer to
// a body or fixture between steps (it walks the world's body list every step), so destroying bodies
// and fixtures between steps is always safe.
#pragma once

#include <memory>

#include <box2d/box2d.h>

#include "fluid/status.h"
#include "fluid/world.h"

namespace coupling {

/// How the coupled step advances Box2D.
struct CouplingDef {
    /// Box2D solver iterations for each b2World::Step call (one per fluid substep).
    int velocityIterations = 8;
    int positionIterations = 3;
};

/// Counters of the last step's particle-fixture contacts.
struct CouplingStats {
    int contacts = 0;          ///< particle-fixture contacts resolved, summed over substeps
    int bodiesTouched = 0;     ///< distinct dynamic bodies that received fluid impulses
    int pushedOut = 0;         ///< particles found inside a solid and moved out without an impulse
    int destroyedInside = 0;   ///< particles found more than h inside a solid (spawned there) and destroyed
    int energyLimited = 0;     ///< body impulses scaled down so the body gained no more energy than the fluid gave
};

class CoupledWorld {
public:
    /// Attaches a new fluid world (from fluidDef; its gravity is replaced by the b2World's) to world,
    /// which must outlive the CoupledWorld.
    static fluid::Result<std::unique_ptr<CoupledWorld>> create(b2World* world, const fluid::WorldDef& fluidDef,
                                                               const CouplingDef& def = CouplingDef{});
    ~CoupledWorld();

    fluid::World& fluid() { return *fluid_; }
    const fluid::World& fluid() const { return *fluid_; }
    b2World& box2d() { return *world_; }

    /// Advances fluid and bodies by dt [s]: the fluid's substeps, each followed by one b2World::Step of
    /// the substep's length. Call this instead of b2World::Step.
    fluid::Status step(float dt);

    /// Shifts the origin of both worlds (b2World::ShiftOrigin and fluid::World::shiftOrigin) [m].
    void shiftOrigin(const b2Vec2& newOrigin);

    /// Particles whose centre lies inside a polygon or circle fixture by more than `depth` [m].
    int countParticlesInside(float depth) const;

    /// Contacts of the last step.
    const CouplingStats& stats() const { return stats_; }

private:
    CoupledWorld(b2World* world, std::unique_ptr<fluid::World> fluid, const CouplingDef& def);
    class Hooks;
    b2World* world_;
    std::unique_ptr<fluid::World> fluid_;
    CouplingDef def_;
    CouplingStats stats_;
    std::unique_ptr<Hooks> hooks_;
};

}  // namespace coupling
