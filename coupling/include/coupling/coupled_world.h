// A fluid world attached to a user-owned Box2D 2.4 b2World and stepped together with it: bodies
// reflect particles, particles push bodies (see coupled_world.cpp for the step order).
//
// The game keeps owning its b2World, its bodies, its listeners and user data: the coupling takes none
// of Box2D's single slots (destruction listener, contact listener, user data) and never dereferences a
// body or fixture pointer kept from an earlier step (it walks the world's body list every step; the
// contact events and body forces of the last step keep pointers only to compare them), so destroying
// bodies and fixtures between steps is always safe.
//
// Threads: step() is called from one thread (the library spreads its work over its TaskSystem inside
// the call). While a step runs, no other call on the CoupledWorld or its fluid worlds is safe, mutating
// or not. The read-only views of the last completed step (contact events, fluidForce, stats, the fluid
// worlds' columns) stay valid until the next step (or a destroy call) begins.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <box2d/box2d.h>

#include "fluid/debug_draw.h"
#include "fluid/status.h"
#include "fluid/world.h"

namespace coupling {

/// A particle began or ended touching a fixture (see CoupledWorld::contactBeginEvents). A contact
/// exists in a step when the particle touched the fixture in any substep of it.
struct ContactEvent {
    fluid::ParticleId particle;  ///< the particle (in an end event it may have been destroyed)
    b2Fixture* fixture = nullptr; ///< nullptr in an end event after CoupledWorld::onFixtureDestroyed or
                                  ///< onBodyDestroyed; without that call, a destroyed fixture's old
                                  ///< address: compare it, never dereference it
    b2Body* body = nullptr;       ///< the fixture's body; nullptr after onBodyDestroyed (same caveat)
    b2Vec2 point;                 ///< point on the fixture's surface [m]; in an end event the last known
    b2Vec2 normal;                ///< unit normal out of the fixture at point; in an end event the last known
    int fluidWorld = 0;           ///< index of the particle's fluid world (CoupledWorld::fluid(index))
};

/// What the fluid did to one body during the last step.
struct BodyFluidForce {
    b2Vec2 force{0.0f, 0.0f};  ///< total impulse the fluid applied / the step's dt [N per metre of depth]
    float torque = 0.0f;       ///< about the body's centre of mass [N m per metre of depth]
    int contacts = 0;          ///< particle contacts with the body, summed over substeps
};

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

    /// The fluid world from create (index 0).
    fluid::World& fluid() { return fluid(0); }
    const fluid::World& fluid() const { return fluid(0); }
    b2World& box2d() { return *world_; }

    /// Several fluid worlds per b2World. addFluidWorld attaches another one (gravity replaced by the
    /// b2World's, like create) and returns its index (>= 1; create's is 0). All fluid worlds collide
    /// with the same bodies and push them; they do not see each other's particles.
    fluid::Result<int> addFluidWorld(const fluid::WorldDef& def);
    int fluidWorldCount() const;
    /// Fluid world `index` in [0, fluidWorldCount()); an index out of range gives world 0.
    fluid::World& fluid(int index);
    const fluid::World& fluid(int index) const;
    /// A paused fluid world is not simulated: its particles neither move nor collide (bodies pass
    /// through them and get nothing from them) and keep their state bit for bit until unpaused. The
    /// same switch as fluid(index).setPaused(paused). Fails on a bad index.
    fluid::Status setPaused(int index, bool paused);
    /// False for a bad index.
    bool paused(int index) const;

    /// Advances fluid and bodies by dt [s]. Call this instead of b2World::Step.
    ///  - One fluid world running (the usual case): its own substeps, each followed by one
    ///    b2World::Step of the substep's length.
    ///  - Several running: n = the largest substep count any of them plans; every running world is
    ///    stepped with n substeps of dt / n in lockstep (each substep: every world's substep, then one
    ///    b2World::Step with all their impulses). Each world's profile() then shows its last substep.
    ///  - None running (all paused): one b2World::Step(dt).
    /// Fails without changing anything on a non-finite or non-positive dt.
    fluid::Status step(float dt);

    /// Shifts the origin of both worlds (b2World::ShiftOrigin and fluid::World::shiftOrigin) [m].
    void shiftOrigin(const b2Vec2& newOrigin);

    /// Particles (of every fluid world, paused ones included) whose centre lies inside a polygon or
    /// circle fixture by more than `depth` [m].
    int countParticlesInside(float depth) const;

    /// Contacts of the last step.
    const CouplingStats& stats() const { return stats_; }

    /// Contact events of the last step, for particles whose material has MaterialDef::reportContacts
    /// (others cost nothing). Begin: the (particle, fixture) pair touched in this step and not in the
    /// previous one. End: it touched in the previous step and not in this one, also because the
    /// particle, the fixture or its body was destroyed. Pairs are keyed by the fixture's address:
    /// when the game destroys a fixture or body between steps, it should tell the coupling
    /// (onFixtureDestroyed / onBodyDestroyed, e.g. from its own b2DestructionListener), or a new
    /// fixture at the same address touching the same particle is taken for the old one, and the end
    /// event carries the destroyed fixture's address (not to be dereferenced).
    const std::vector<ContactEvent>& contactBeginEvents() const;
    const std::vector<ContactEvent>& contactEndEvents() const;
    /// The game destroyed (or is about to destroy) a fixture: the last step's contacts with it end in
    /// the next step with fixture = nullptr (body kept: it is still alive). Only compares pointers.
    void onFixtureDestroyed(b2Fixture* fixture);
    /// The game destroyed (or is about to destroy) a body: the last step's contacts with its fixtures
    /// end in the next step with fixture = body = nullptr, and fluidForce(body) reads zero.
    void onBodyDestroyed(b2Body* body);

    /// What the fluid (all running fluid worlds) gave a dynamic body in the last step; a zero struct
    /// for a body the fluid did not touch (and for static and kinematic bodies, which it cannot push).
    /// Only compares the pointer.
    BodyFluidForce fluidForce(const b2Body* body) const;

    /// Records every particle-body contact of each step for debugDraw, not only those of
    /// reportContacts materials (off by default: a scene that never asks pays nothing).
    void setRecordContacts(bool record);
    /// Draws every fluid world (fluid::World::debugDraw) and, with kDrawContacts, the last step's
    /// recorded particle-body contacts (those of reportContacts materials, all with setRecordContacts)
    /// as points on the body's surface with its outward normal.
    void debugDraw(fluid::DebugDraw& draw, std::uint32_t flags = fluid::kDrawAll) const;

private:
    CoupledWorld(b2World* world, std::unique_ptr<fluid::World> fluid, const CouplingDef& def);
    class Hooks;
    struct Shared;
    struct State;
    /// Adds a fluid world with its hooks; returns its index.
    int attach(std::unique_ptr<fluid::World> fluid);
    fluid::Status stepLockstep(float dt);
    void advanceBodies(float dt);  // applies the substep's impulses, then one b2World::Step(dt)
    int countInside(const fluid::World& fluid, float depth) const;
    b2World* world_;
    CouplingDef def_;
    CouplingStats stats_;
    std::unique_ptr<State> state_;
};

}  // namespace coupling
