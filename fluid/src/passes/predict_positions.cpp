// Prediction pass of Clavet et al. 2005, Algorithm 1: save xPrev, advance x to its predicted position.
#include "predict_positions.h"

#include "particle_store.h"

namespace fluid {

void predictPositions(PassContext& ctx) {
    ParticleStore& p = ctx.particles;
    const std::size_t n = p.position.size();
    for (std::size_t i = 0; i < n; ++i) {
        p.previous[i] = p.position[i];
        p.position[i] = p.position[i] + ctx.dt * p.velocity[i];
    }
}

}  // namespace fluid
