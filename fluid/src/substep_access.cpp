// SubstepAccess: what a solid collider may read and change of the particles during a substep.
#include "fluid/solid_hooks.h"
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

void SubstepAccess::destroyLater(int particle) {
    World::Impl& w = world_.impl();
    if (w.buried.size() != w.particles.position.size()) w.buried.assign(w.particles.position.size(), 0);
    if (!w.buried[static_cast<std::size_t>(particle)]) ++w.buriedCount;
    w.buried[static_cast<std::size_t>(particle)] = 1;
}

const std::vector<BoundarySample>& SubstepAccess::boundarySamples() const { return world_.impl().boundaries.samples; }

}  // namespace fluid
