// Impulses the particles give each dynamic body during one substep, accumulated and applied once per
// body, equal and opposite to what the bodies gave the particles.
#pragma once

#include <vector>

#include <box2d/box2d.h>

#include "body_forces.h"

namespace coupling {

struct CouplingStats;

class BodyImpulses {
public:
    /// Starts a substep: no body has impulses.
    void clear() { entries_.clear(); }
    /// Slot of a body for this substep (added on first use).
    int slotOf(b2Body* body);
    /// Adds a collision impulse [N s] at a world point, and the kinetic energy [J] the particle lost
    /// in giving it (energy-limited in apply()); counts one particle contact.
    void add(int slot, const b2Vec2& impulse, const b2Vec2& worldPoint, float energyGiven);
    /// The body's velocity at a world point with this substep's collision impulses so far included
    /// [m/s], so that each further particle meets the body as the earlier ones left it (many light
    /// particles cannot together push a body past their own speed).
    b2Vec2 velocityAt(int slot, const b2Vec2& worldPoint) const;
    /// Adds a pressure impulse [N s] at a world point: the fluid's pressure on the body's surface
    /// (buoyancy), whose energy comes from the fluid's weight, so it is not energy-limited.
    void addPressure(int slot, const b2Vec2& impulse, const b2Vec2& worldPoint);
    /// Applies every body's sum once (waking it). If a body would gain more kinetic energy than the
    /// fluid lost in its contacts (a light body among many particles), its impulse is scaled down so
    /// that it gains exactly that much: the fluid cannot shoot a body out. What each body received is
    /// added to forces.
    void apply(CouplingStats& stats, BodyForceLog& forces);

private:
    struct Entry {
        b2Body* body;
        b2Vec2 linear;      // collisions
        float angular;
        float energyGiven;
        b2Vec2 pressureLinear;
        float pressureAngular;
        int contacts;
    };
    std::vector<Entry> entries_;
};

}  // namespace coupling
