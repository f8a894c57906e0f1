// Mean free-surface height of a resting pool (see free_surface.h).
#include "scenes/free_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace scenes {

double meanFreeSurfaceHeight(const fluid::World& world, const SceneBounds& bounds) {
    const fluid::Aabb& tank = bounds.tank;
    const float h = world.interactionRadius();
    const int columns = std::max(1, static_cast<int>(std::ceil(bounds.width() / h)));
    const double none = -std::numeric_limits<double>::infinity();
    std::vector<double> top(columns, none);
    const fluid::Aabb box = bounds.escapeBox();
    const fluid::Vec2* x = world.positions();
    const int n = world.particleCount();
    for (int i = 0; i < n; ++i) {
        const fluid::Vec2 p = x[i];
        if (!(p.x >= box.lower.x && p.x <= box.upper.x && p.y >= box.lower.y && p.y <= box.upper.y)) continue;
        const int c = std::min(columns - 1, std::max(0, static_cast<int>((p.x - tank.lower.x) / h)));
        top[c] = std::max(top[c], double(p.y));
    }
    double sum = 0.0;
    int used = 0;
    for (const double y : top) {
        if (y == none) continue;
        sum += y;
        ++used;
    }
    if (used == 0) return std::numeric_limits<double>::quiet_NaN();
    return sum / used + 0.5 * world.spacing();
}

}  // namespace scenes
