// What the fluid gave each dynamic body during one coupled step (the impulses BodyImpulses applied,
// summed over substeps), keyed by body address: only compared, never dereferenced.
#pragma once

#include <vector>

#include <box2d/box2d.h>

namespace coupling {

class BodyForceLog {
public:
    struct Entry {
        const b2Body* body;
        b2Vec2 impulse;        // [N s]
        float angularImpulse;  // about the body's centre of mass [N m s]
        int contacts;
    };
    /// Starts a step: no body has received anything.
    void clear() { entries_.clear(); }
    /// Adds one substep's applied impulse and contact count for a body.
    void add(const b2Body* body, const b2Vec2& impulse, float angularImpulse, int contacts);
    /// The step's totals for a body, or null if the fluid did not touch it.
    const Entry* find(const b2Body* body) const;
    /// Forgets a body the game destroyed (its address may be reused).
    void forget(const b2Body* body);

private:
    std::vector<Entry> entries_;
};

}  // namespace coupling
