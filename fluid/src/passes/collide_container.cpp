// Container collision (Clavet et al. 2005 §6, static walls only): particles beyond a wall, inset by
// half a spacing (the particle radius), are projected back onto it; the wall removes the normal
// motion and friction slows the tangential motion of this substep.
// Deviation from the paper: friction is Coulomb-limited: the tangential displacement shrinks by at
// most mu times the normal correction (mu times the normal impulse, in position form), so a particle
// resting on the floor decelerates at mu g whatever the substep; the paper scales it by a constant.
#include "collide_container.h"

#include <algorithm>
#include <cmath>

#include "material_table.h"
#include "parallel_loops.h"
#include "particle_store.h"

namespace fluid {
namespace {

// Shrinks the tangential displacement (relative to the wall) by up to limit, never reversing it.
float frictionDisplacement(float tangential, float limit) {
    const float magnitude = std::max(std::fabs(tangential) - limit, 0.0f);
    return std::copysign(magnitude, tangential);
}

}  // namespace

void collideContainer(PassContext& ctx) {
    ParticleStore& p = ctx.particles;
    const ContainerDef& c = ctx.def.container;
    const float r = 0.5f * ctx.spacing;
    const float lowX = c.box.lower.x + r, highX = c.box.upper.x - r;
    const float lowY = c.box.lower.y + r, highY = c.box.upper.y - r;
    forEachParticleRange(*ctx.tasks, p.size(), [&](int begin, int end) {
        for (int i = begin; i < end; ++i) {
            Vec2 x = p.position[i];
            const Vec2 x0 = p.previous[i];
            const float mu = std::sqrt(c.friction * ctx.materials.friction[p.material[i]]);
            float depthX = 0.0f, depthY = 0.0f;
            if (x.x < lowX) depthX = lowX - x.x, x.x = lowX;
            else if (x.x > highX) depthX = x.x - highX, x.x = highX;
            if (x.y < lowY) depthY = lowY - x.y, x.y = lowY;
            else if (x.y > highY) depthY = x.y - highY, x.y = highY;
            if (depthY > 0.0f) x.x = x0.x + frictionDisplacement(x.x - x0.x, mu * depthY);
            if (depthX > 0.0f) x.y = x0.y + frictionDisplacement(x.y - x0.y, mu * depthX);
            p.position[i] = x;
        }
    });
}

}  // namespace fluid
