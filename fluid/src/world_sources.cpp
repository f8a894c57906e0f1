// World: emitters, sinks, lifetimes, forces, destruction events, pause, run-time material changes
// and render interpolation (the game-facing controls around the solver).
#include <cmath>
#include <limits>
#include <string>

#include "particle_sources.h"
#include "world_impl.h"
#include "world_validation.h"

namespace fluid {
namespace {

Status checkIndex(const World& world, int index, const char* call) {
    if (index >= 0 && index < world.particleCount()) return Status::ok();
    return Status::error(std::string(call) + ": index " + std::to_string(index) + " out of range (particles: " +
                         std::to_string(world.particleCount()) + ")");
}

Status checkRange(const World& world, int first, int count, const char* call) {
    if (first >= 0 && count >= 0 && first <= world.particleCount() && count <= world.particleCount() - first)
        return Status::ok();
    return Status::error(std::string(call) + ": range [" + std::to_string(first) + ", " + std::to_string(first) +
                         " + " + std::to_string(count) + ") out of range (particles: " +
                         std::to_string(world.particleCount()) + ")");
}

Status checkVector(Vec2 v, const char* call, const char* what) {
    if (isFinite(v)) return Status::ok();
    return Status::error(std::string(call) + ": " + what + " must be finite");
}

}  // namespace

Result<EmitterId> World::createEmitter(const EmitterDef& def) {
    Result<EmitterId> r;
    r.status = validateEmitterDef(def, materialCount());
    if (!r.status) return r;
    Emitter e;
    e.def = def;
    impl_->emitters.push_back(e);
    r.value = static_cast<EmitterId>(impl_->emitters.size() - 1);
    return r;
}

Status World::destroyEmitter(EmitterId id) {
    if (id < 0 || id >= static_cast<int>(impl_->emitters.size()) || !impl_->emitters[id].alive)
        return Status::error("destroyEmitter: no such emitter (" + std::to_string(id) + ")");
    impl_->emitters[id].alive = false;
    return Status::ok();
}

Result<SinkId> World::createSink(const SinkDef& def) {
    Result<SinkId> r;
    r.status = validateRegionDef(def.region, "SinkDef.region");
    if (!r.status) return r;
    impl_->sinks.push_back(Impl::Sink{def, true});
    r.value = static_cast<SinkId>(impl_->sinks.size() - 1);
    return r;
}

Status World::destroySink(SinkId id) {
    if (id < 0 || id >= static_cast<int>(impl_->sinks.size()) || !impl_->sinks[id].alive)
        return Status::error("destroySink: no such sink (" + std::to_string(id) + ")");
    impl_->sinks[id].alive = false;
    return Status::ok();
}

Status World::setLifetime(int index, float lifetime) {
    Status s = checkIndex(*this, index, "setLifetime");
    if (!s) return s;
    if (!std::isfinite(lifetime) || lifetime < 0.0f)
        return Status::error("setLifetime: lifetime must be finite and >= 0 (got " + std::to_string(lifetime) + ")");
    ParticleStore& p = impl_->particles;
    if (lifetime == 0.0f && !p.hasDeathTime()) return Status::ok();
    p.enableDeathTime();
    p.deathTime[static_cast<std::size_t>(index)] =
        lifetime > 0.0f ? impl_->time + lifetime : std::numeric_limits<double>::infinity();
    return Status::ok();
}

double World::remainingLifetime(int index) const {
    const ParticleStore& p = impl_->particles;
    if (index < 0 || index >= p.size() || !p.hasDeathTime()) return std::numeric_limits<double>::infinity();
    return p.deathTime[static_cast<std::size_t>(index)] - impl_->time;
}

Status World::applyForce(int index, Vec2 force) { return applyForce(index, 1, force); }

Status World::applyForce(int first, int count, Vec2 force) {
    Status s = checkRange(*this, first, count, "applyForce");
    if (s) s = checkVector(force, "applyForce", "force");
    if (!s) return s;
    Impl& w = *impl_;
    for (int i = first; i < first + count; ++i) {
        const float mass = w.materials.mass[w.particles.material[static_cast<std::size_t>(i)]];
        w.pendingForces.push_back(Impl::PendingForce{w.particles.idAt(i), (1.0f / mass) * force});
    }
    return Status::ok();
}

Status World::applyImpulse(int index, Vec2 impulse) { return applyImpulse(index, 1, impulse); }

Status World::applyImpulse(int first, int count, Vec2 impulse) {
    Status s = checkRange(*this, first, count, "applyImpulse");
    if (s) s = checkVector(impulse, "applyImpulse", "impulse");
    if (!s) return s;
    Impl& w = *impl_;
    for (int i = first; i < first + count; ++i) {
        Vec2& v = w.particles.velocity[static_cast<std::size_t>(i)];
        v = v + (1.0f / w.materials.mass[w.particles.material[static_cast<std::size_t>(i)]]) * impulse;
    }
    return Status::ok();
}

namespace {

// Calls fn(index) for every living particle of an existing object, through its record's handles.
template <class Fn>
void forEachObjectParticle(const World::Impl& w, ObjectId id, Fn&& fn) {
    for (const ParticleId& pid : w.objects[static_cast<std::size_t>(id)].ids) {
        const int i = w.particles.indexOf(pid);
        if (i >= 0) fn(i);
    }
}

// Mass of an object's living particles [kg], or 0 when it has none.
double objectMass(const World::Impl& w, ObjectId id) {
    double mass = 0.0;
    forEachObjectParticle(w, id, [&](int i) { mass += w.materials.mass[w.particles.material[static_cast<std::size_t>(i)]]; });
    return mass;
}

Status checkObjectAlive(const World::Impl& w, ObjectId id, const char* call) {
    Status s = w.checkObject(id);
    return s ? s : Status::error(std::string(call) + ": " + s.message());
}

}  // namespace

Status World::applyObjectForce(ObjectId id, Vec2 force) {
    Status s = checkObjectAlive(*impl_, id, "applyObjectForce");
    if (s) s = checkVector(force, "applyObjectForce", "force");
    if (!s) return s;
    Impl& w = *impl_;
    const double mass = objectMass(w, id);
    if (mass <= 0.0) return Status::ok();
    const Vec2 a = static_cast<float>(1.0 / mass) * force;  // the same acceleration for every particle
    forEachObjectParticle(w, id, [&](int i) { w.pendingForces.push_back(Impl::PendingForce{w.particles.idAt(i), a}); });
    return Status::ok();
}

Status World::applyObjectImpulse(ObjectId id, Vec2 impulse) {
    Status s = checkObjectAlive(*impl_, id, "applyObjectImpulse");
    if (s) s = checkVector(impulse, "applyObjectImpulse", "impulse");
    if (!s) return s;
    Impl& w = *impl_;
    const double mass = objectMass(w, id);
    if (mass <= 0.0) return Status::ok();
    const Vec2 dv = static_cast<float>(1.0 / mass) * impulse;
    forEachObjectParticle(w, id, [&](int i) {
        Vec2& v = w.particles.velocity[static_cast<std::size_t>(i)];
        v = v + dv;
    });
    return Status::ok();
}

const std::vector<DestructionEvent>& World::destructionEvents() const { return impl_->destructionEvents; }

void World::setPaused(bool paused) { impl_->paused = paused; }
bool World::paused() const { return impl_->paused; }

Status World::setMaterial(MaterialId id, const MaterialDef& def) {
    if (id >= materialCount())
        return Status::error("setMaterial: no material " + std::to_string(id) + " (materials: " +
                             std::to_string(materialCount()) + ")");
    Status s = validateMaterialDef(def);
    if (!s) return s;
    Impl& w = *impl_;
    const float rest = def.restDensity > 0.0f ? def.restDensity : w.lattice.density;
    const float rho0 = rest + nearPressureOffset(w.lattice, def.nearStiffnessRatio);
    w.materials.replace(id, def, w.spacing, rest, rho0);
    return Status::ok();
}

void World::setRenderInterpolation(bool enabled) {
    ParticleStore& p = impl_->particles;
    if (enabled) p.enableStepStart();
    else p.disableStepStart();
}

void World::interpolatedPositions(float alpha, Vec2* out) const {
    const ParticleStore& p = impl_->particles;
    if (out == nullptr) return;
    if (!p.hasStepStart() || !std::isfinite(alpha)) {
        for (int i = 0; i < p.size(); ++i) out[i] = p.position[static_cast<std::size_t>(i)];
        return;
    }
    for (int i = 0; i < p.size(); ++i) {
        const Vec2 a = p.stepStart[static_cast<std::size_t>(i)], b = p.position[static_cast<std::size_t>(i)];
        out[i] = a + alpha * (b - a);
    }
}

}  // namespace fluid
