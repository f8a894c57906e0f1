// Nozzle emission; see nozzle.h.
#include "nozzle.h"

#include <algorithm>
#include <cmath>

#include "neighbor_grid.h"
#include "particle_store.h"

namespace fluid {

int Nozzle::emit(ParticleStore& particles, const NeighborGrid& grid, float spacing, std::uint32_t color, double time,
                 float dt, int capacity) {
    if (!alive || time < def.startTime || time > def.stopTime) return 0;
    const int gridded = static_cast<int>(grid.order().size());
    const int firstNew = std::min(gridded, particles.size());
    auto occupied = [&](Vec2 p) {
        const float close2 = 0.25f * spacing * spacing;
        for (int i : nearby_)
            if (dot(particles.position[static_cast<std::size_t>(i)] - p, particles.position[static_cast<std::size_t>(i)] - p) < close2)
                return true;
        for (int i = firstNew; i < particles.size(); ++i)  // spawned since the grid was built
            if (dot(particles.position[static_cast<std::size_t>(i)] - p, particles.position[static_cast<std::size_t>(i)] - p) < close2)
                return true;
        return false;
    };
    const float speed = length(def.velocity);
    const Vec2 along = (1.0f / speed) * def.velocity;
    const Vec2 across{-along.y, along.x};
    const int perRow = std::max(1, static_cast<int>(std::floor(def.width / spacing + 1e-4f)));
    advanced += speed * dt;
    nearby_.clear();
    if (advanced >= spacing && gridded <= particles.size()) {
        const float reach = 0.5f * def.width + 2.0f * spacing + advanced;
        grid.gatherInBox(Aabb{def.position - Vec2{reach, reach}, def.position + Vec2{reach, reach}}, spacing, nearby_);
    }
    int spawned = 0;
    while (advanced >= spacing) {
        advanced -= spacing;
        for (int k = 0; k < perRow; ++k) {
            if (def.maxParticles > 0 && emitted >= def.maxParticles) return spawned;
            if (spawned >= capacity) continue;  // the world is full: the row is lost, the stream goes on
            const float offset = (static_cast<float>(k) - 0.5f * static_cast<float>(perRow - 1)) * spacing;
            const Vec2 pos = def.position + offset * across + advanced * along;
            if (occupied(pos)) continue;
            particles.add(pos, def.velocity, def.material, color, 0);
            ++emitted;
            ++spawned;
        }
    }
    return spawned;
}

}  // namespace fluid
