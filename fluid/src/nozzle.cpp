// Nozzle emission; see nozzle.h.
#include "nozzle.h"

#include <algorithm>
#include <cmath>

#include "particle_store.h"

namespace fluid {

void Nozzle::emit(ParticleStore& particles, float spacing, std::uint32_t color, double time, float dt) {
    if (!alive || time < def.startTime || time > def.stopTime) return;
    const float speed = length(def.velocity);
    const Vec2 along = (1.0f / speed) * def.velocity;
    const Vec2 across{-along.y, along.x};
    const int perRow = std::max(1, static_cast<int>(std::floor(def.width / spacing + 1e-4f)));
    advanced += speed * dt;
    while (advanced >= spacing) {
        advanced -= spacing;
        for (int k = 0; k < perRow; ++k) {
            if (def.maxParticles > 0 && emitted >= def.maxParticles) return;
            const float offset = (static_cast<float>(k) - 0.5f * static_cast<float>(perRow - 1)) * spacing;
            const Vec2 pos = def.position + offset * across + advanced * along;
            particles.add(pos, def.velocity, def.material, color, 0);
            ++emitted;
        }
    }
}

}  // namespace fluid
