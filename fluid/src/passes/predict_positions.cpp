// Prediction pass of Clavet et al. 2005, Algorithm 1: save xPrev, advance x to its predicted position.
#include "predict_positions.h"

#include "parallel_loops.h"
#include "particle_store.h"

namespace fluid {

void predictPositions(PassContext& ctx) {
    ParticleStore& p = ctx.particles;
    forEachParticleRange(*ctx.tasks, p.size(), [&](int begin, int end) {
        for (int i = begin; i < end; ++i) {
            p.previous[i] = p.position[i];
            p.position[i] = p.position[i] + ctx.dt * p.velocity[i];
        }
    });
}

}  // namespace fluid
