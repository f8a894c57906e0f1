// World::debugDraw: particles in one batch, springs and the container's walls as segments.
#include "world_impl.h"

namespace fluid {

void World::debugDraw(DebugDraw& draw, std::uint32_t flags) const {
    const Impl& w = *impl_;
    if ((flags & kDrawContainer) && w.def.container.enabled) {
        const Aabb& b = w.def.container.box;
        const std::uint32_t wall = 0xff808080u;
        draw.drawSegment(b.lower, {b.upper.x, b.lower.y}, wall);
        draw.drawSegment({b.upper.x, b.lower.y}, b.upper, wall);
        draw.drawSegment(b.upper, {b.lower.x, b.upper.y}, wall);
        draw.drawSegment({b.lower.x, b.upper.y}, b.lower, wall);
    }
    if ((flags & kDrawSprings) && !w.springs.empty()) {
        const std::uint32_t springColor = 0xffe0e0e0u;
        for (int k = 0; k < w.springs.size(); ++k) {
            const int a = w.particles.indexOfSlot(w.springs.slotA[k]);
            const int b = w.particles.indexOfSlot(w.springs.slotB[k]);
            if (a < 0 || b < 0) continue;
            draw.drawSegment(w.particles.position[a], w.particles.position[b], springColor);
        }
    }
    if ((flags & kDrawParticles) && w.particles.size() > 0) {
        draw.drawParticles(w.particles.position.data(), w.particles.color.data(), w.particles.size(),
                           0.5f * w.spacing);
    }
}

}  // namespace fluid
