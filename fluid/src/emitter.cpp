// Emitter spawning; see emitter.h.
#include "emitter.h"

#include <algorithm>
#include <cmath>

#include "particle_store.h"

namespace fluid {

Vec2 Emitter::point(std::uint64_t n) const {
    // 1/g and 1/g^2 with g the plastic number (the real root of x^3 = x + 1).
    constexpr double a1 = 0.7548776662466927, a2 = 0.5698402909980532;
    const double u = std::fmod(0.5 + a1 * static_cast<double>(n), 1.0);
    const double v = std::fmod(0.5 + a2 * static_cast<double>(n), 1.0);
    const RegionDef& r = def.region;
    if (r.kind == RegionDef::Kind::box) {
        return Vec2{static_cast<float>(r.box.lower.x + u * (r.box.upper.x - r.box.lower.x)),
                    static_cast<float>(r.box.lower.y + v * (r.box.upper.y - r.box.lower.y))};
    }
    // Area-uniform in the disc: radius sqrt(u), angle 2 pi v.
    const double rad = r.radius * std::sqrt(u), angle = 6.283185307179586 * v;
    return Vec2{static_cast<float>(r.center.x + rad * std::cos(angle)),
                static_cast<float>(r.center.y + rad * std::sin(angle))};
}

int Emitter::emit(ParticleStore& particles, float spacing, std::uint32_t color, double time, float dt,
                  int capacity) {
    if (!alive || time < def.startTime || time > def.stopTime) return 0;
    owed += static_cast<double>(def.rate) * dt;
    if (owed < 1.0) return 0;
    // The particles near the region, by one pass over all of them: the grid may be stale (particles
    // destroyed since it was built shift every index), and a pass costs about a nanosecond per
    // particle, only in substeps where the emitter spawns.
    const float reach = spacing;
    const Aabb box = def.region.kind == RegionDef::Kind::box
                         ? def.region.box
                         : Aabb{def.region.center - Vec2{def.region.radius, def.region.radius},
                                def.region.center + Vec2{def.region.radius, def.region.radius}};
    nearby_.clear();
    for (int i = 0; i < particles.size(); ++i) {
        const Vec2 x = particles.position[static_cast<std::size_t>(i)];
        if (x.x >= box.lower.x - reach && x.x <= box.upper.x + reach && x.y >= box.lower.y - reach &&
            x.y <= box.upper.y + reach)
            nearby_.push_back(i);
    }
    const int firstNew = particles.size();
    const float close2 = 0.25f * spacing * spacing;
    auto near = [&](int i, Vec2 p) {
        const Vec2 d = particles.position[static_cast<std::size_t>(i)] - p;
        return dot(d, d) < close2;
    };
    auto occupied = [&](Vec2 p) {
        for (int i : nearby_)
            if (near(i, p)) return true;
        for (int i = firstNew; i < particles.size(); ++i)  // spawned by this call
            if (near(i, p)) return true;
        return false;
    };
    int spawned = 0;
    while (owed >= 1.0) {
        owed -= 1.0;
        if (def.maxParticles > 0 && emitted >= def.maxParticles) break;
        if (spawned >= capacity) break;
        const Vec2 p = point(sequence++);
        if (occupied(p)) continue;
        particles.add(p, def.velocity, def.material, color, 0);
        ++emitted;
        ++spawned;
    }
    owed = std::min(owed, 1.0);  // a refused or stopped emitter does not build up a backlog
    return spawned;
}

}  // namespace fluid
