// Square-lattice fills of shapes; see lattice_fill.h.
#include "lattice_fill.h"

#include <algorithm>
#include <cmath>

namespace fluid {
namespace {
// Tolerance on "a whole number of spacings" so that a 1 m box at 0.02 m spacing gives 50, not 49.
constexpr double kCountTolerance = 1e-4;
}

void latticeInBox(const Aabb& box, float spacing, std::vector<Vec2>& out) {
    const double s = spacing;
    const long nx = static_cast<long>(std::floor((double(box.upper.x) - box.lower.x) / s + kCountTolerance));
    const long ny = static_cast<long>(std::floor((double(box.upper.y) - box.lower.y) / s + kCountTolerance));
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i)
            out.push_back(Vec2{static_cast<float>(box.lower.x + (i + 0.5) * s),
                               static_cast<float>(box.lower.y + (j + 0.5) * s)});
}

void latticeInCircle(Vec2 center, float radius, float spacing, std::vector<Vec2>& out) {
    const long reach = static_cast<long>(std::ceil(double(radius) / spacing));
    for (long j = -reach; j <= reach; ++j)
        for (long i = -reach; i <= reach; ++i) {
            const double dx = double(i) * spacing, dy = double(j) * spacing;
            if (dx * dx + dy * dy < double(radius) * radius)
                out.push_back(Vec2{static_cast<float>(center.x + dx), static_cast<float>(center.y + dy)});
        }
}

void latticeInConvexPolygon(const Vec2* v, int count, float spacing, std::vector<Vec2>& out) {
    Aabb box{v[0], v[0]};
    double area2 = 0.0;
    for (int k = 0; k < count; ++k) {
        box.lower = Vec2{std::min(box.lower.x, v[k].x), std::min(box.lower.y, v[k].y)};
        box.upper = Vec2{std::max(box.upper.x, v[k].x), std::max(box.upper.y, v[k].y)};
        area2 += double(cross(v[k], v[(k + 1) % count]));
    }
    const double winding = area2 >= 0.0 ? 1.0 : -1.0;
    std::vector<Vec2> sites;
    latticeInBox(box, spacing, sites);
    for (const Vec2& p : sites) {
        bool inside = true;
        for (int k = 0; k < count && inside; ++k) {
            const Vec2 a = v[k], b = v[(k + 1) % count];
            inside = winding * double(cross(b - a, p - a)) >= 0.0;
        }
        if (inside) out.push_back(p);
    }
}

}  // namespace fluid
