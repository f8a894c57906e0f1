// Interior particles: more than h from the free surface, the walls and the bodies (see interior_particles.h).
#include "scenes/interior_particles.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace scenes {
namespace {

using CellKey = std::uint64_t;

CellKey cellKey(std::int64_t cx, std::int64_t cy) {
    return (static_cast<CellKey>(static_cast<std::uint32_t>(cx)) << 32) |
           static_cast<CellKey>(static_cast<std::uint32_t>(cy));
}

bool farFromWalls(fluid::Vec2 p, const SceneBounds& bounds, float h) {
    const fluid::Aabb& t = bounds.tank;
    return p.x - t.lower.x > h && t.upper.x - p.x > h && p.y - t.lower.y > h &&
           (bounds.openTop || t.upper.y - p.y > h);
}

}  // namespace

void classifyInterior(const fluid::World& world, const SceneBounds& bounds, InteriorSet& out,
                      const NearSolidTest& nearSolid) {
    const int n = world.particleCount();
    const fluid::Vec2* x = world.positions();
    const fluid::MaterialId* material = world.materials();
    const float h = world.interactionRadius();

    world.computeDensities(out.densities);
    out.restDensities.resize(n);
    out.surface.assign(n, 0);
    out.interior.assign(n, 0);
    out.interiorCount = 0;
    out.surfaceCount = 0;

    // Surface particles and their grid cells.
    std::vector<std::pair<CellKey, int>> cells;
    for (int i = 0; i < n; ++i) {
        out.restDensities[i] = world.restDensity(material[i]);
        if (!fluid::isFinite(x[i]) || !std::isfinite(out.densities[i])) continue;
        if (out.densities[i] < kSurfaceDensityFraction * out.restDensities[i]) {
            out.surface[i] = 1;
            ++out.surfaceCount;
            const auto cx = static_cast<std::int64_t>(std::floor(x[i].x / h));
            const auto cy = static_cast<std::int64_t>(std::floor(x[i].y / h));
            cells.emplace_back(cellKey(cx, cy), i);
        }
    }
    std::sort(cells.begin(), cells.end());

    const float hSquared = h * h;
    auto surfaceWithinH = [&](fluid::Vec2 p) {
        const auto cx = static_cast<std::int64_t>(std::floor(p.x / h));
        const auto cy = static_cast<std::int64_t>(std::floor(p.y / h));
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
            for (std::int64_t dy = -1; dy <= 1; ++dy) {
                const CellKey key = cellKey(cx + dx, cy + dy);
                auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(key, -1));
                for (; it != cells.end() && it->first == key; ++it) {
                    const fluid::Vec2 d = x[it->second] - p;
                    if (fluid::dot(d, d) < hSquared) return true;
                }
            }
        }
        return false;
    };

    for (int i = 0; i < n; ++i) {
        if (out.surface[i] || !fluid::isFinite(x[i]) || !std::isfinite(out.densities[i])) continue;
        if (!farFromWalls(x[i], bounds, h) || surfaceWithinH(x[i])) continue;
        if (nearSolid && nearSolid(x[i], h)) continue;
        out.interior[i] = 1;
        ++out.interiorCount;
    }
}

}  // namespace scenes
