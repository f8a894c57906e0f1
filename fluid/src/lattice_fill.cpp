// Triangular-lattice fills of shapes; see lattice_fill.h.
#include "lattice_fill.h"

#include <algorithm>
#include <cmath>

#include "hex_lattice.h"

namespace fluid {
namespace {
// Tolerance on "a whole number of spacings" so that a 1 m box at 0.02 m spacing gives 50, not 49.
constexpr double kCountTolerance = 1e-4;
}

void latticeInBox(const Aabb& box, float spacing, std::vector<Vec2>& out) {
    // Every site at least a quarter pitch inside the box, in rows shifted alternately by a quarter and
    // three quarters of a site: the block fills the box as far as the lattice allows.
    const double rows = HexLattice::rowPitch() * spacing, sites = HexLattice::sitePitch() * spacing;
    const double width = double(box.upper.x) - box.lower.x, height = double(box.upper.y) - box.lower.y;
    const long ny = static_cast<long>(std::floor(height / rows + 0.25 + kCountTolerance));
    for (long j = 0; j < ny; ++j) {
        const double shift = (j % 2 == 0) ? 0.25 : 0.75;
        const long nx = static_cast<long>(std::floor(width / sites - shift + 0.75 + kCountTolerance));
        for (long i = 0; i < nx; ++i)
            out.push_back(Vec2{static_cast<float>(box.lower.x + (double(i) + shift) * sites),
                               static_cast<float>(box.lower.y + (double(j) + 0.5) * rows)});
    }
}

void latticeInCircle(Vec2 center, float radius, float spacing, std::vector<Vec2>& out) {
    const long reach = static_cast<long>(std::ceil(double(radius) / (HexLattice::rowPitch() * spacing))) + 1;
    for (long j = -reach; j <= reach; ++j)
        for (long i = -reach - 1; i <= reach; ++i) {
            double x, y;
            HexLattice::site(i, j, x, y);
            const double dx = x * spacing, dy = y * spacing;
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
