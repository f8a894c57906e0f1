// The particle-fixture contacts of one coupled step, and the begin/end events against the previous
// step. Pointers are only compared, never dereferenced: the game may destroy a fixture between
// steps and Box2D may hand its address to a new one.
#pragma once

#include <cstdint>
#include <vector>

#include <box2d/box2d.h>

#include "coupling/coupled_world.h"

namespace coupling {

class ContactLog {
public:
    /// Starts a step: no contact recorded yet, last step's events cleared.
    void beginStep();
    /// Records particle `id` of fluid world `world` at fixture (of body) during a substep; point and
    /// normal in world coordinates [m]. touched = a real contact; otherwise the particle is only near
    /// the surface, which keeps a contact of the previous step alive but begins none (hysteresis: a
    /// resting particle nudged off the surface by the fluid's pressure does not end and re-begin its
    /// contact). reported = the material asked for events (others are recorded only for debugDraw).
    void record(fluid::ParticleId id, int world, b2Fixture* fixture, b2Body* body, const b2Vec2& point,
                const b2Vec2& normal, bool reported, bool touched);
    /// Ends a step: one contact per (particle, fixture) pair, keeping its last point, and the events.
    void finishStep();

    /// The game destroyed a fixture (its contacts of the last step end with fixture null, body kept) or
    /// a body (fixture and body null).
    void fixtureDestroyed(const b2Fixture* fixture);
    void bodyDestroyed(const b2Body* body);
    /// The last step's events.
    const std::vector<ContactEvent>& begins() const { return begins_; }
    const std::vector<ContactEvent>& ends() const { return ends_; }

    struct Record {
        std::uint32_t slot;
        std::uint32_t generation;
        int world;
        b2Fixture* fixture;
        b2Body* body;
        b2Vec2 point;
        b2Vec2 normal;
        std::uint32_t sequence;  // order of recording, so the last touch of a pair wins
        bool reported;
        bool touched;
        bool gone;               // fixture or body destroyed since (told by the game)
        bool drop;               // near only, and no contact to keep: not a contact of this step
    };
    /// The last completed step's contacts, one per pair.
    const std::vector<Record>& contacts() const { return previous_; }

private:
    std::vector<Record> current_;
    std::vector<Record> previous_;
    std::vector<ContactEvent> begins_;
    std::vector<ContactEvent> ends_;
    std::uint32_t sequence_ = 0;
};

}  // namespace coupling
