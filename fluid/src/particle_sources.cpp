// Emitters, nozzles, sinks, lifetimes and the particle limit; see particle_sources.h.
#include "particle_sources.h"

#include <algorithm>
#include <limits>

namespace fluid {

void World::Impl::removeMarked(const std::vector<std::uint8_t>& remove, DestructionReason reason) {
    for (std::size_t i = 0; i < remove.size() && i < particles.position.size(); ++i) {
        if (!remove[i]) continue;
        DestructionEvent e;
        e.id = particles.idAt(static_cast<int>(i));
        e.userData = particles.userData[i];
        e.position = particles.position[i];
        e.reason = reason;
        destructionEvents.push_back(e);
    }
    particles.removeMarked(remove);
    springs.removeDangling(particles);
}

namespace {

// Destroys the `count` oldest particles (smallest birth numbers).
void destroyOldest(World::Impl& w, int count) {
    ParticleStore& p = w.particles;
    if (count <= 0 || p.size() == 0) return;
    count = std::min(count, p.size());
    w.birthScratch.assign(p.birth.begin(), p.birth.end());
    std::nth_element(w.birthScratch.begin(), w.birthScratch.begin() + (count - 1), w.birthScratch.end());
    const std::uint64_t newestDropped = w.birthScratch[static_cast<std::size_t>(count - 1)];
    w.sourceRemoval.assign(static_cast<std::size_t>(p.size()), 0);
    for (int i = 0; i < p.size(); ++i) w.sourceRemoval[static_cast<std::size_t>(i)] = p.birth[static_cast<std::size_t>(i)] <= newestDropped;
    w.removeMarked(w.sourceRemoval, DestructionReason::limit);
}

bool insideAnySink(const World::Impl& w, Vec2 x) {
    for (const World::Impl::Sink& s : w.sinks)
        if (s.alive && s.def.region.contains(x)) return true;
    return false;
}

}  // namespace

int makeRoomFor(World::Impl& w, int wanted) {
    const int limit = w.def.maxParticles;
    if (limit <= 0 || wanted <= 0) return std::max(wanted, 0);
    wanted = std::min(wanted, limit);
    const int free = limit - w.particles.size();
    if (wanted <= free) return wanted;
    if (w.def.limitPolicy == ParticleLimitPolicy::refuse) return std::max(free, 0);
    destroyOldest(w, wanted - free);
    return wanted;
}

void setLifetimes(World::Impl& w, int first, float lifetime) {
    if (lifetime <= 0.0f || first >= w.particles.size()) return;
    w.particles.enableDeathTime();
    const double death = w.time + static_cast<double>(lifetime);
    for (int i = first; i < w.particles.size(); ++i) w.particles.deathTime[static_cast<std::size_t>(i)] = death;
}

void expireParticles(World::Impl& w) {
    ParticleStore& p = w.particles;
    if (!p.hasDeathTime()) return;
    int count = 0;
    w.sourceRemoval.assign(static_cast<std::size_t>(p.size()), 0);
    for (int i = 0; i < p.size(); ++i) {
        const bool expired = p.deathTime[static_cast<std::size_t>(i)] <= w.time;
        w.sourceRemoval[static_cast<std::size_t>(i)] = expired;
        count += expired;
    }
    if (count > 0) w.removeMarked(w.sourceRemoval, DestructionReason::lifetime);
}

void emitAndDrain(World::Impl& w, float dt) {
    ParticleStore& p = w.particles;
    // Capacity for this pass: under refuse, what is left below the limit; under destroyOldest, any
    // amount (the oldest make room afterwards, so the new particles are never the ones to go).
    const int limit = w.def.maxParticles;
    const bool refuse = limit > 0 && w.def.limitPolicy == ParticleLimitPolicy::refuse;
    const int unlimited = std::numeric_limits<int>::max();
    for (Nozzle& n : w.nozzles) {
        const int first = p.size();
        const int capacity = refuse ? std::max(0, limit - p.size()) : unlimited;
        n.emit(p, w.grid, w.spacing, w.materials.def(n.def.material).color, w.time, dt, capacity);
        setLifetimes(w, first, n.def.lifetime);
    }
    for (Emitter& e : w.emitters) {
        const int first = p.size();
        const int capacity = refuse ? std::max(0, limit - p.size()) : unlimited;
        const std::uint32_t color = e.def.color != 0 ? e.def.color : w.materials.def(e.def.material).color;
        e.emit(p, w.spacing, color, w.time, dt, capacity);
        setLifetimes(w, first, e.def.lifetime);
    }
    // Sinks after the sources: the nozzles' look-up of the last grid stays valid until something goes.
    bool anySink = false;
    for (const World::Impl::Sink& s : w.sinks) anySink |= s.alive;
    if (anySink) {
        int count = 0;
        w.sourceRemoval.assign(static_cast<std::size_t>(p.size()), 0);
        for (int i = 0; i < p.size(); ++i) {
            const bool in = insideAnySink(w, p.position[static_cast<std::size_t>(i)]);
            w.sourceRemoval[static_cast<std::size_t>(i)] = in;
            count += in;
        }
        if (count > 0) w.removeMarked(w.sourceRemoval, DestructionReason::sink);
    }
    if (limit > 0 && !refuse && p.size() > limit) destroyOldest(w, p.size() - limit);
}

void applyPendingForces(World::Impl& w, float dt) {
    for (const World::Impl::PendingForce& f : w.pendingForces) {
        const int i = w.particles.indexOf(f.id);
        if (i >= 0) w.particles.velocity[static_cast<std::size_t>(i)] = w.particles.velocity[static_cast<std::size_t>(i)] + dt * f.acceleration;
    }
    w.pendingForces.clear();
}

}  // namespace fluid
