// Accumulation and application of the fluid's impulses on bodies; see body_impulses.h.
#include "body_impulses.h"

#include <algorithm>
#include <cmath>

#include "coupling/coupled_world.h"

namespace coupling {

int BodyImpulses::slotOf(b2Body* body) {
    for (std::size_t k = 0; k < entries_.size(); ++k)
        if (entries_[k].body == body) return static_cast<int>(k);
    entries_.push_back(Entry{body, b2Vec2(0.0f, 0.0f), 0.0f, 0.0f, b2Vec2(0.0f, 0.0f), 0.0f, 0});
    return static_cast<int>(entries_.size() - 1);
}

void BodyImpulses::add(int slot, const b2Vec2& impulse, const b2Vec2& worldPoint, float energyGiven) {
    Entry& e = entries_[static_cast<std::size_t>(slot)];
    e.linear += impulse;
    e.angular += b2Cross(worldPoint - e.body->GetWorldCenter(), impulse);
    e.energyGiven += energyGiven;
    ++e.contacts;
}

b2Vec2 BodyImpulses::velocityAt(int slot, const b2Vec2& worldPoint) const {
    const Entry& e = entries_[static_cast<std::size_t>(slot)];
    const b2Body* b = e.body;
    const float mass = b->GetMass();
    const float inertia = b->GetInertia() - mass * b->GetLocalCenter().LengthSquared();
    const b2Vec2 v = b->GetLinearVelocity() + (mass > 0.0f ? 1.0f / mass : 0.0f) * e.linear;
    const float w = b->GetAngularVelocity() + (inertia > 0.0f ? e.angular / inertia : 0.0f);
    return v + b2Cross(w, worldPoint - b->GetWorldCenter());
}

void BodyImpulses::addPressure(int slot, const b2Vec2& impulse, const b2Vec2& worldPoint) {
    Entry& e = entries_[static_cast<std::size_t>(slot)];
    e.pressureLinear += impulse;
    e.pressureAngular += b2Cross(worldPoint - e.body->GetWorldCenter(), impulse);
}

void BodyImpulses::apply(CouplingStats& stats, BodyForceLog& forces) {
    for (Entry& e : entries_) {
        b2Body* b = e.body;
        const float mass = b->GetMass();
        const float inertia = b->GetInertia() - mass * b->GetLocalCenter().LengthSquared();  // about the centre
        if (mass <= 0.0f) continue;
        b->ApplyLinearImpulseToCenter(e.pressureLinear, true);
        b->ApplyAngularImpulse(e.pressureAngular, true);
        // Kinetic energy gained with the collision impulse scaled by s: s * first + s^2 * second.
        const b2Vec2 v = b->GetLinearVelocity();
        const float w = b->GetAngularVelocity();
        const float first = b2Dot(v, e.linear) + w * e.angular;
        const float second = 0.5f * e.linear.LengthSquared() / mass +
                             (inertia > 0.0f ? 0.5f * e.angular * e.angular / inertia : 0.0f);
        const float allowed = std::max(e.energyGiven, 0.0f);
        float s = 1.0f;
        if (first + second > allowed && second > 0.0f) {
            s = (-first + std::sqrt(std::max(first * first + 4.0f * second * allowed, 0.0f))) / (2.0f * second);
            s = std::min(std::max(s, 0.0f), 1.0f);
            ++stats.energyLimited;
        }
        b->ApplyLinearImpulseToCenter(s * e.linear, true);
        b->ApplyAngularImpulse(s * e.angular, true);
        forces.add(b, e.pressureLinear + s * e.linear, e.pressureAngular + s * e.angular, e.contacts);
        ++stats.bodiesTouched;
    }
}

}  // namespace coupling
