// SubstepAccess: what a solid collider may read and change of the particles during a substep.
#include "fluid/solid_hooks.h"

#include <cmath>

#include "fluid/world.h"
#include "world_impl.h"

namespace fluid {

int SubstepAccess::count() const { return world_.impl().particles.size(); }
float SubstepAccess::dt() const { return dt_; }
float SubstepAccess::interactionRadius() const { return world_.impl().radius; }
float SubstepAccess::spacing() const { return world_.impl().spacing; }
Vec2* SubstepAccess::positions() { return world_.impl().particles.position.data(); }
Vec2* SubstepAccess::previous() { return world_.impl().particles.previous.data(); }
const MaterialId* SubstepAccess::materials() const { return world_.impl().particles.material.data(); }
float SubstepAccess::mass(MaterialId m) const { return world_.impl().materials.mass[m]; }
const MaterialDef& SubstepAccess::material(MaterialId m) const { return world_.impl().materials.def(m); }
Aabb SubstepAccess::bounds() const { return world_.bounds(); }

void SubstepAccess::particlesNear(const Aabb& box, std::vector<int>& out) const {
    const World::Impl& w = world_.impl();
    if (w.grid.order().size() == w.particles.position.size()) {
        w.grid.gatherInBox(box, w.radius, out);
        return;
    }
    // Outside a substep (the grid is stale): every particle is a candidate.
    for (int i = 0; i < w.particles.size(); ++i) out.push_back(i);
}

float SubstepAccess::boundaryReach() const { return world_.impl().boundaryKernel.reach(); }

void SubstepAccess::addBoundarySample(int particle, Vec2 normal, float distance, int solid, Vec2 surfaceVelocity,
                                      float friction) {
    World::Impl& w = world_.impl();
    w.boundaries.samples.push_back(BoundarySample{particle, normal, distance,
                                                  w.particles.position[static_cast<std::size_t>(particle)], solid,
                                                  Vec2{}, surfaceVelocity, friction, 0.0f});
}

bool SubstepAccess::wantsSolidAreas() const { return world_.impl().def.solver.coarseProjection; }

void SubstepAccess::addSolidArea(Vec2 position, float area, int body) {
    if (!isFinite(position) || !std::isfinite(area) || !(area > 0.0f)) return;  // nothing to take space
    ProjectionSolids& solids = world_.impl().solids;
    if (body >= static_cast<int>(solids.bodies.size())) body = -1;
    solids.areas.push_back(SolidArea{position, area, body < 0 ? -1 : body});
}

int SubstepAccess::addMovableBody(Vec2 centre, float mass, float inertia, Vec2 velocity, float angularVelocity) {
    const bool valid = isFinite(centre) && std::isfinite(mass) && std::isfinite(inertia) && mass > 0.0f &&
                       inertia > 0.0f && isFinite(velocity) && std::isfinite(angularVelocity);
    if (!valid) return -1;
    std::vector<MovableBody>& bodies = world_.impl().solids.bodies;
    bodies.push_back(MovableBody{centre, mass, inertia, velocity, angularVelocity});
    return static_cast<int>(bodies.size()) - 1;
}

void SubstepAccess::addSolidOutline(Vec2 position, Vec2 normal, float length, int body) {
    ProjectionSolids& solids = world_.impl().solids;
    if (body < 0 || body >= static_cast<int>(solids.bodies.size())) return;
    if (!isFinite(position) || !isFinite(normal) || !std::isfinite(length) || !(length > 0.0f)) return;
    solids.outlines.push_back(SolidOutline{position, normal, length, body, Vec2{}});
}

const std::vector<SolidOutline>& SubstepAccess::solidOutlines() const { return world_.impl().solids.outlines; }

void SubstepAccess::destroyLater(int particle) {
    World::Impl& w = world_.impl();
    if (w.buried.size() != w.particles.position.size()) w.buried.assign(w.particles.position.size(), 0);
    if (!w.buried[static_cast<std::size_t>(particle)]) ++w.buriedCount;
    w.buried[static_cast<std::size_t>(particle)] = 1;
}

const std::vector<BoundarySample>& SubstepAccess::boundarySamples() const { return world_.impl().boundaries.samples; }

}  // namespace fluid
