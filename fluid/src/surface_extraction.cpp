// Marching squares over Clavet's density field; see fluid/surface.h for the field and the output.
#include "fluid/surface.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "fluid/world.h"

namespace fluid {
namespace {

Status validateSurfaceDef(const SurfaceDef& def) {
    if (!std::isfinite(def.cellSize) || def.cellSize < 0.0f)
        return Status::error("SurfaceDef.cellSize must be finite and >= 0 (got " + std::to_string(def.cellSize) + ")");
    if (!std::isfinite(def.isoLevel) || def.isoLevel <= 0.0f || def.isoLevel > 1.5f)
        return Status::error("SurfaceDef.isoLevel must be in (0, 1.5] (got " + std::to_string(def.isoLevel) + ")");
    return Status::ok();
}

// A point where the contour crosses a cell edge; `leaves` when walking the cell's corners
// counter-clockwise goes from wet to dry across it.
struct Crossing {
    Vec2 point;
    bool leaves;
};

}  // namespace

Status SurfaceExtractor::extract(const World& world, const SurfaceDef& def, std::vector<Vec2>& segments) {
    segments.clear();
    nodesX_ = nodesY_ = 0;
    Status s = validateSurfaceDef(def);
    if (!s) return s;
    const int n = world.particleCount();
    if (n == 0) return s;
    const float h = world.interactionRadius();
    const float cell = def.cellSize > 0.0f ? def.cellSize : 0.5f * world.spacing();
    const float iso = def.isoLevel * world.restDensity(0);
    const Aabb b = world.bounds();
    // Nodes from h below the lowest particle to at least h above the highest: phi is 0 on the border.
    const Vec2 origin = b.lower - Vec2{h, h};
    const double countX = std::ceil((double(b.upper.x) - b.lower.x + 2.0 * h) / cell) + 1.0;
    const double countY = std::ceil((double(b.upper.y) - b.lower.y + 2.0 * h) / cell) + 1.0;
    if (!(countX * countY <= double(kMaxNodes)))
        return Status::error("extractSurface: the grid needs " + std::to_string(countX * countY) + " nodes (over " +
                             std::to_string(kMaxNodes) + "); raise SurfaceDef.cellSize (got " +
                             std::to_string(def.cellSize) + ")");
    const int nx = static_cast<int>(countX), ny = static_cast<int>(countY);
    // One expression for a node's coordinates, shared by the splat and the edge crossings, so that
    // neighbouring cells compute bit-identical crossing points and the loops close exactly.
    auto nodeX = [&](int ix) { return origin.x + float(ix) * cell; };
    auto nodeY = [&](int iy) { return origin.y + float(iy) * cell; };

    // Splat each particle's kernel onto the nodes within h, in particle order.
    field_.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0.0f);
    const float inverseH = 1.0f / h, h2 = h * h;
    const Vec2* x = world.positions();
    for (int i = 0; i < n; ++i) {
        const Vec2 p = x[i];
        const int ix0 = std::max(0, static_cast<int>(std::floor((p.x - h - origin.x) / cell)));
        const int ix1 = std::min(nx - 1, static_cast<int>(std::ceil((p.x + h - origin.x) / cell)));
        const int iy0 = std::max(0, static_cast<int>(std::floor((p.y - h - origin.y) / cell)));
        const int iy1 = std::min(ny - 1, static_cast<int>(std::ceil((p.y + h - origin.y) / cell)));
        for (int iy = iy0; iy <= iy1; ++iy) {
            const float dy = nodeY(iy) - p.y;
            float* row = field_.data() + static_cast<std::size_t>(iy) * nx;
            for (int ix = ix0; ix <= ix1; ++ix) {
                const float dx = nodeX(ix) - p.x;
                const float r2 = dx * dx + dy * dy;
                if (r2 >= h2) continue;
                const float q = 1.0f - std::sqrt(r2) * inverseH;
                row[ix] += q * q;
            }
        }
    }
    nodesX_ = nx;
    nodesY_ = ny;
    origin_ = origin;
    cell_ = cell;

    // Crossing on the edge from node (ix0, iy0) to the next node right (horizontal) or up (vertical),
    // always interpolated from that lower node.
    auto crossing = [&](int ix, int iy, bool horizontal, float va, float vb) {
        const float t = (iso - va) / (vb - va);
        if (horizontal) return Vec2{nodeX(ix) + t * (nodeX(ix + 1) - nodeX(ix)), nodeY(iy)};
        return Vec2{nodeX(ix), nodeY(iy) + t * (nodeY(iy + 1) - nodeY(iy))};
    };
    for (int iy = 0; iy + 1 < ny; ++iy) {
        for (int ix = 0; ix + 1 < nx; ++ix) {
            // Corners counter-clockwise from the lower left.
            const float v[4] = {field(ix, iy), field(ix + 1, iy), field(ix + 1, iy + 1), field(ix, iy + 1)};
            const bool wet[4] = {v[0] >= iso, v[1] >= iso, v[2] >= iso, v[3] >= iso};
            const int wetCount = wet[0] + wet[1] + wet[2] + wet[3];
            if (wetCount == 0 || wetCount == 4) continue;
            Crossing c[4];
            int count = 0;
            if (wet[0] != wet[1]) c[count++] = {crossing(ix, iy, true, v[0], v[1]), wet[0]};
            if (wet[1] != wet[2]) c[count++] = {crossing(ix + 1, iy, false, v[1], v[2]), wet[1]};
            if (wet[2] != wet[3]) c[count++] = {crossing(ix, iy + 1, true, v[3], v[2]), wet[2]};
            if (wet[3] != wet[0]) c[count++] = {crossing(ix, iy, false, v[0], v[3]), wet[3]};
            // The fluid is on the left of a segment that runs from a leaving crossing to an entering
            // one. Crossings alternate around the cell; each leaving crossing joins the entering one
            // after it, except in a saddle whose centre is dry, where it joins the one before it (the
            // two wet corners are cut off separately).
            const bool saddleCentreDry = count == 4 && 0.25f * (v[0] + v[1] + v[2] + v[3]) < iso;
            for (int k = 0; k < count; ++k) {
                if (!c[k].leaves) continue;
                const int other = saddleCentreDry ? (k + count - 1) % count : (k + 1) % count;
                const Vec2 a = c[k].point, e = c[other].point;
                if (a.x == e.x && a.y == e.y) continue;  // corner exactly at the iso value
                segments.push_back(a);
                segments.push_back(e);
            }
        }
    }
    return s;
}

Status extractSurface(const World& world, const SurfaceDef& def, std::vector<Vec2>& segments) {
    SurfaceExtractor extractor;
    return extractor.extract(world, def, segments);
}

}  // namespace fluid
