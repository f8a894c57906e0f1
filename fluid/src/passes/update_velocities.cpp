// Velocity pass of Clavet et al. 2005, Algorithm 1: velocities from positions, with a speed cap and a
// non-finite check so that a blow-up is reported instead of spreading.
// Deviation from the paper: the speed cap (|v| <= 2 maxMoveFraction h / dt) is ours.
#include "update_velocities.h"

#include <atomic>
#include <cmath>

#include "parallel_loops.h"
#include "particle_store.h"

namespace fluid {

int updateVelocities(PassContext& ctx, std::vector<std::uint8_t>& nonFinite) {
    ParticleStore& p = ctx.particles;
    const std::size_t n = p.position.size();
    const float inverseDt = 1.0f / ctx.dt;
    // Twice the motion limit the substep planner plans for: a flow the planner saw never reaches it,
    // while a blow-up (fluid spawned inside a body, say) cannot outrun the neighbour search.
    const float maxSpeed = 2.0f * ctx.def.solver.maxMoveFraction * ctx.radius * inverseDt;
    std::atomic<int> anyBad{0};
    forEachParticleRange(*ctx.tasks, p.size(), [&](int begin, int end) {
        int bad = 0;
        for (int i = begin; i < end; ++i) {
            Vec2 v = inverseDt * (p.position[i] - p.previous[i]);
            const float speed2 = dot(v, v);
            if (speed2 > maxSpeed * maxSpeed) v = (maxSpeed / std::sqrt(speed2)) * v;
            p.velocity[i] = v;
            bad += !isFinite(v) || !isFinite(p.position[i]);
        }
        if (bad > 0) anyBad.fetch_add(bad, std::memory_order_relaxed);
    });
    const int bad = anyBad.load();
    if (bad == 0) return 0;
    // Rare (a blow-up): mark them on one thread.
    nonFinite.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) nonFinite[i] = !isFinite(p.velocity[i]) || !isFinite(p.position[i]);
    return bad;
}

}  // namespace fluid
