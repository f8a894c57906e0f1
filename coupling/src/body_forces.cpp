// Per-body totals of the fluid's impulses over a step; see body_forces.h. A linear search: a step
// touches few bodies (BodyImpulses::slotOf does the same).
#include "body_forces.h"

namespace coupling {

void BodyForceLog::add(const b2Body* body, const b2Vec2& impulse, float angularImpulse, int contacts) {
    for (Entry& e : entries_) {
        if (e.body != body) continue;
        e.impulse += impulse;
        e.angularImpulse += angularImpulse;
        e.contacts += contacts;
        return;
    }
    entries_.push_back(Entry{body, impulse, angularImpulse, contacts});
}

const BodyForceLog::Entry* BodyForceLog::find(const b2Body* body) const {
    for (const Entry& e : entries_)
        if (e.body == body) return &e;
    return nullptr;
}

void BodyForceLog::forget(const b2Body* body) {
    for (std::size_t k = 0; k < entries_.size(); ++k) {
        if (entries_[k].body != body) continue;
        entries_[k] = entries_.back();
        entries_.pop_back();
        return;
    }
}

}  // namespace coupling
