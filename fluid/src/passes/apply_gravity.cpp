// Gravity pass of Clavet et al. 2005, Algorithm 1: v += dt g for every particle (times its material's
// gravityScale when some material has one).
#include "apply_gravity.h"

#include "parallel_loops.h"
#include "material_table.h"
#include "particle_store.h"

namespace fluid {

void applyGravity(PassContext& ctx) {
    const Vec2 dv = ctx.dt * ctx.def.gravity;
    Vec2* v = ctx.particles.velocity.data();
    if (ctx.materials.anyGravityScaled()) {
        const MaterialId* m = ctx.particles.material.data();
        const float* scale = ctx.materials.gravityScale.data();
        forEachParticleRange(*ctx.tasks, ctx.particles.size(), [&](int begin, int end) {
            for (int i = begin; i < end; ++i) v[i] = v[i] + scale[m[i]] * dv;
        });
        return;
    }
    forEachParticleRange(*ctx.tasks, ctx.particles.size(), [&](int begin, int end) {
        for (int i = begin; i < end; ++i) v[i] = v[i] + dv;
    });
}

}  // namespace fluid
