// Whole-state checks every scene takes after every step (see state_checks.h).
#include "scenes/state_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scenes {

int countEscaped(const fluid::World& world, const SceneBounds& bounds) {
    const fluid::Aabb box = bounds.escapeBox();
    const float tolerance =
        1e-5f * std::max(box.upper.x - box.lower.x, box.upper.y - box.lower.y);
    const fluid::Vec2* x = world.positions();
    const int n = world.particleCount();
    int escaped = 0;
    for (int i = 0; i < n; ++i) {
        // Written so that NaN fails the test and counts as escaped.
        const bool inside = x[i].x >= box.lower.x - tolerance && x[i].x <= box.upper.x + tolerance &&
                            x[i].y >= box.lower.y - tolerance && x[i].y <= box.upper.y + tolerance;
        if (!inside) ++escaped;
    }
    return escaped;
}

float maxSpeed(const fluid::World& world) {
    const fluid::Vec2* v = world.velocities();
    const int n = world.particleCount();
    float maxSquared = 0.0f;
    for (int i = 0; i < n; ++i) {
        const float squared = fluid::dot(v[i], v[i]);
        if (!std::isfinite(squared)) return std::numeric_limits<float>::quiet_NaN();
        maxSquared = std::max(maxSquared, squared);
    }
    return std::sqrt(maxSquared);
}

bool allFinite(const fluid::World& world) {
    const fluid::Vec2* x = world.positions();
    const fluid::Vec2* v = world.velocities();
    const int n = world.particleCount();
    for (int i = 0; i < n; ++i) {
        if (!fluid::isFinite(x[i]) || !fluid::isFinite(v[i])) return false;
    }
    return true;
}

}  // namespace scenes
