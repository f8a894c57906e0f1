// Boundary samples: container walls and grouping by particle; see boundary_samples.h.
#include "boundary_samples.h"

#include <cmath>

#include "material_table.h"
#include "particle_store.h"

namespace fluid {

void BoundarySamples::addContainerWalls(const ParticleStore& p, const MaterialTable& materials,
                                        const ContainerDef& c, float reach) {
    const Aabb& b = c.box;
    for (int i = 0; i < p.size(); ++i) {
        const Vec2 x = p.position[static_cast<std::size_t>(i)];
        const float d[4] = {x.x - b.lower.x, b.upper.x - x.x, x.y - b.lower.y, b.upper.y - x.y};
        const Vec2 n[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (int k = 0; k < 4; ++k) {
            if (d[k] >= reach) continue;
            const float mu = std::sqrt(c.friction * materials.friction[p.material[static_cast<std::size_t>(i)]]);
            samples.push_back(BoundarySample{i, n[k], d[k], x, -1, Vec2{}, Vec2{}, mu, 0.0f});
        }
    }
}

void BoundarySamples::finish(int particleCount) {
    start.assign(static_cast<std::size_t>(particleCount) + 1, 0);
    for (const BoundarySample& s : samples) ++start[static_cast<std::size_t>(s.particle) + 1];
    for (int i = 0; i < particleCount; ++i) start[i + 1] += start[i];
    scratch_.resize(samples.size());
    std::vector<int>& cursor = start;  // reuse: advance each particle's cursor, then shift back
    for (const BoundarySample& s : samples) scratch_[static_cast<std::size_t>(cursor[s.particle]++)] = s;
    for (int i = particleCount; i > 0; --i) start[i] = start[i - 1];
    start[0] = 0;
    samples.swap(scratch_);
}

void BoundarySamples::applyFriction(ParticleStore& p, const MaterialTable& materials, float dt) {
    for (BoundarySample& w : samples) {
        if (w.push <= 0.0f || w.friction <= 0.0f) continue;
        const std::size_t i = static_cast<std::size_t>(w.particle);
        const Vec2 tangent{-w.normal.y, w.normal.x};
        // Only the motion the particle brought into the substep (its velocity) is braked; the
        // relaxation's own tangential displacements are pressure, not sliding.
        const float slide = dt * dot(p.velocity[i] - w.surfaceVelocity, tangent);
        const float limit = w.friction * w.push;
        const float brake = slide > limit ? limit : (slide < -limit ? -limit : slide);
        p.position[i] = p.position[i] - brake * tangent;
        w.impulse = w.impulse - (materials.mass[p.material[i]] * brake / dt) * tangent;
    }
}

}  // namespace fluid
