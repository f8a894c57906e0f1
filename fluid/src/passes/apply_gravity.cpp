// Gravity pass of Clavet et al. 2005, Algorithm 1: v += dt g for every particle.
#include "apply_gravity.h"

#include "particle_store.h"

namespace fluid {

void applyGravity(PassContext& ctx) {
    const Vec2 dv = ctx.dt * ctx.def.gravity;
    for (Vec2& v : ctx.particles.velocity) v = v + dv;
}

}  // namespace fluid
