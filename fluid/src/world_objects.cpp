// World: elastic and plastic objects (Clavet et al. 2005 §5.1): lattice fills whose neighbouring
// particles are joined by springs at creation, and queries on them.
#include <algorithm>
#include <cmath>
#include <string>

#include "fluid/world.h"
#include "lattice_fill.h"
#include "neighbor_grid.h"
#include "particle_sources.h"
#include "world_impl.h"
#include "world_validation.h"

namespace fluid {
namespace {

// Smallest object that has an inside (and springs to hold it).
constexpr int kMinObjectParticles = 3;

Result<ObjectId> createObject(World::Impl& w, const std::vector<Vec2>& sites, const ObjectDef& def, const char* call) {
    Result<ObjectId> r;
    if (static_cast<int>(sites.size()) < kMinObjectParticles) {
        r.status = Status::error(std::string(call) + ": the shape holds " + std::to_string(sites.size()) +
                                 " particles at this spacing; an object needs at least " +
                                 std::to_string(kMinObjectParticles));
        return r;
    }
    // An object is created whole or not at all: under the particle limit it must fit (refuse), or
    // fit once the oldest particles make room (destroyOldest).
    const int limit = w.def.maxParticles, wanted = static_cast<int>(sites.size());
    const bool fits = limit <= 0 || (w.def.limitPolicy == ParticleLimitPolicy::refuse ? w.particles.size() + wanted <= limit
                                                                                        : wanted <= limit);
    if (!fits || makeRoomFor(w, wanted) < wanted) {
        r.status = Status::error(std::string(call) + ": " + std::to_string(wanted) +
                                 " particles do not fit under WorldDef.maxParticles = " + std::to_string(limit));
        return r;
    }
    const ObjectId id = static_cast<ObjectId>(w.objects.size());
    World::Impl::ObjectRecord record;
    record.kind = def.kind;
    const std::uint32_t color = def.color != 0 ? def.color : w.materials.def(def.material).color;
    std::vector<std::uint32_t> slots;
    for (const Vec2& p : sites) {
        const ParticleId pid = w.particles.add(p, def.velocity, def.material, color, 0, id);
        record.ids.push_back(pid);
        record.rest.push_back(p);
        slots.push_back(pid.slot);
    }
    // Springs between the object's particles within h of each other, rest length = their distance.
    Plasticity plasticity;
    plasticity.yieldStretch = plasticity.yieldCompression = def.yieldRatio;
    plasticity.rateStretch = plasticity.rateCompression = def.plasticity;
    const SpringKind kind = def.kind == ObjectKind::plastic ? SpringKind::plastic : SpringKind::elastic;
    NeighborGrid grid;
    grid.build(sites.data(), static_cast<int>(sites.size()), w.radius);
    std::vector<int> candidates;
    const std::vector<int>& order = grid.order();
    for (const CellRun& run : grid.runs()) {
        candidates.clear();
        grid.gatherCandidates(run.cellX, run.cellY, candidates);
        for (int a = run.begin; a < run.end; ++a)
            for (int c : candidates) {
                const int i = order[a], j = order[c];
                if (i >= j) continue;
                const float d = length(sites[j] - sites[i]);
                if (d < w.radius)
                    w.springs.add(slots[i], slots[j], d, def.stiffness * w.springScale, kind, plasticity, def.breakRatio, id);
            }
    }
    w.objects.push_back(std::move(record));
    r.value = id;
    return r;
}

}  // namespace

Result<ObjectId> World::createObjectBox(const Aabb& box, const ObjectDef& def) {
    Result<ObjectId> r;
    r.status = validateObjectDef(def, materialCount());
    if (r.status) r.status = validateBoxShape(box, "createObjectBox");
    if (!r.status) return r;
    impl_->fillSites.clear();
    latticeInBox(box, impl_->spacing, impl_->fillSites);
    return createObject(*impl_, impl_->fillSites, def, "createObjectBox");
}

Result<ObjectId> World::createObjectCircle(Vec2 center, float radius, const ObjectDef& def) {
    Result<ObjectId> r;
    r.status = validateObjectDef(def, materialCount());
    if (r.status) r.status = validateCircleShape(center, radius, "createObjectCircle");
    if (!r.status) return r;
    impl_->fillSites.clear();
    latticeInCircle(center, radius, impl_->spacing, impl_->fillSites);
    return createObject(*impl_, impl_->fillSites, def, "createObjectCircle");
}

Result<ObjectId> World::createObjectPolygon(const Vec2* vertices, int vertexCount, const ObjectDef& def) {
    Result<ObjectId> r;
    r.status = validateObjectDef(def, materialCount());
    if (r.status) r.status = validatePolygonShape(vertices, vertexCount, "createObjectPolygon");
    if (!r.status) return r;
    impl_->fillSites.clear();
    latticeInConvexPolygon(vertices, vertexCount, impl_->spacing, impl_->fillSites);
    return createObject(*impl_, impl_->fillSites, def, "createObjectPolygon");
}

Result<ObjectInfo> World::objectInfo(ObjectId id) const {
    Result<ObjectInfo> r;
    r.status = impl_->checkObject(id);
    if (!r.status) return r;
    const ParticleStore& p = impl_->particles;
    double mass = 0.0, cx = 0.0, cy = 0.0, vx = 0.0, vy = 0.0;
    for (int i = 0; i < p.size(); ++i) {
        if (p.object[static_cast<std::size_t>(i)] != id) continue;
        const double m = impl_->materials.mass[p.material[static_cast<std::size_t>(i)]];
        mass += m;
        cx += m * p.position[static_cast<std::size_t>(i)].x;
        cy += m * p.position[static_cast<std::size_t>(i)].y;
        vx += m * p.velocity[static_cast<std::size_t>(i)].x;
        vy += m * p.velocity[static_cast<std::size_t>(i)].y;
        ++r.value.particleCount;
    }
    for (std::int32_t o : impl_->springs.object) r.value.springCount += o == id;
    if (mass > 0.0) {
        r.value.centerOfMass = Vec2{float(cx / mass), float(cy / mass)};
        r.value.linearVelocity = Vec2{float(vx / mass), float(vy / mass)};
    }
    return r;
}

Status World::destroyObject(ObjectId id) {
    Status s = impl_->checkObject(id);
    if (!s) return s;
    const ParticleStore& p = impl_->particles;
    std::vector<std::uint8_t> remove(p.position.size(), 0);
    for (std::size_t i = 0; i < p.position.size(); ++i) remove[i] = p.object[i] == id;
    impl_->removeMarked(remove);
    impl_->objects[id].alive = false;
    impl_->objects[id].ids.clear();
    impl_->objects[id].rest.clear();
    return Status::ok();
}

const ObjectId* World::objects() const { return impl_->particles.object.data(); }
int World::springCount() const { return impl_->springs.size(); }

Status World::objectRestShape(ObjectId id, std::vector<ParticleId>& ids, std::vector<Vec2>& restPositions) const {
    Status s = impl_->checkObject(id);
    if (!s) return s;
    ids.clear();
    restPositions.clear();
    const World::Impl::ObjectRecord& o = impl_->objects[id];
    for (std::size_t k = 0; k < o.ids.size(); ++k) {
        if (indexOf(o.ids[k]) < 0) continue;
        ids.push_back(o.ids[k]);
        restPositions.push_back(o.rest[k]);
    }
    return Status::ok();
}

}  // namespace fluid
