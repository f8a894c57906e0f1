// World's spatial queries (shape queries, ray casts) and the shape destroys built on the same tests.
// Brute force over the particle column: see the note above the queries in world.h for why the step's
// neighbour grid is not used between steps.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "fluid/world.h"
#include "world_impl.h"
#include "world_validation.h"

namespace fluid {
namespace {

bool inBox(Vec2 x, const Aabb& box) {
    return x.x >= box.lower.x && x.x <= box.upper.x && x.y >= box.lower.y && x.y <= box.upper.y;
}

// Centre in the closed disc; false for every point when the disc is degenerate (NaN compares false).
struct Disc {
    Vec2 center;
    float radiusSquared;
    bool valid;
    Disc(Vec2 c, float r) : center(c), radiusSquared(r * r), valid(isFinite(c) && std::isfinite(r) && r >= 0.0f) {}
    bool contains(Vec2 x) const {
        const float dx = x.x - center.x, dy = x.y - center.y;
        return dx * dx + dy * dy <= radiusSquared;
    }
};

// A validated convex polygon: inside means on the inner side of (or on) every edge. The bounding box,
// grown by a margin far above the edge tests' rounding, only rejects points that surely fail them.
struct ConvexPolygon {
    const Vec2* v;
    int n;
    bool counterClockwise;
    Aabb reject;
    ConvexPolygon(const Vec2* vertices, int count) : v(vertices), n(count) {
        float area = 0.0f;
        reject = Aabb{v[0], v[0]};
        for (int k = 0; k < n; ++k) {
            area += cross(v[k], v[(k + 1) % n]);
            reject.lower = Vec2{std::min(reject.lower.x, v[k].x), std::min(reject.lower.y, v[k].y)};
            reject.upper = Vec2{std::max(reject.upper.x, v[k].x), std::max(reject.upper.y, v[k].y)};
        }
        counterClockwise = area > 0.0f;
        const float scale = std::max({std::fabs(reject.lower.x), std::fabs(reject.lower.y), std::fabs(reject.upper.x),
                                      std::fabs(reject.upper.y)});
        const float margin = 1e-4f * scale + 1e-30f;
        reject.lower = reject.lower - Vec2{margin, margin};
        reject.upper = reject.upper + Vec2{margin, margin};
    }
    bool contains(Vec2 x) const {
        if (!inBox(x, reject)) return false;
        for (int k = 0; k < n; ++k) {
            const Vec2 a = v[k], b = v[k + 1 == n ? 0 : k + 1];
            const float side = cross(b - a, x - a);
            if (counterClockwise ? side < 0.0f : side > 0.0f) return false;
        }
        return true;
    }
};

// Calls report(i) for every particle the shape contains, in index order, until report returns false.
template <class Shape, class Report>
void forEachInside(const World& w, const Shape& shape, Report report) {
    const Vec2* x = w.positions();
    const int n = w.particleCount();
    for (int i = 0; i < n; ++i)
        if (shape.contains(x[i]) && !report(i)) return;
}

struct BoxShape {
    Aabb box;
    bool contains(Vec2 x) const { return inBox(x, box); }
};

// The segment p1 -> p2 against discs of one radius, in double so that fractions near tangency and for
// long rays stay accurate to float precision.
class RaySegment {
public:
    RaySegment(Vec2 p1, Vec2 p2, float radius)
        : ox_(p1.x), oy_(p1.y), dx_(double(p2.x) - p1.x), dy_(double(p2.y) - p1.y), r2_(double(radius) * radius) {
        a_ = dx_ * dx_ + dy_ * dy_;
        valid_ = isFinite(p1) && isFinite(p2) && std::isfinite(a_) && a_ > 0.0 && radius > 0.0f;
        // Any disc the segment touches has its centre within the radius of the segment's box.
        const float margin = 1.001f * radius;
        reject_.lower = Vec2{std::min(p1.x, p2.x) - margin, std::min(p1.y, p2.y) - margin};
        reject_.upper = Vec2{std::max(p1.x, p2.x) + margin, std::max(p1.y, p2.y) + margin};
    }
    bool valid() const { return valid_; }

    /// Fraction t in [0, 1] where the segment enters the disc at c (0 when it starts inside).
    bool enters(Vec2 c, double& t) const {
        if (!inBox(c, reject_)) return false;
        const double mx = ox_ - c.x, my = oy_ - c.y;
        const double outside = mx * mx + my * my - r2_;
        if (outside < 0.0) {
            t = 0.0;
            return true;
        }
        const double b = mx * dx_ + my * dy_;
        if (b >= 0.0) return false;  // moving away (or tangent at the start)
        const double discriminant = b * b - a_ * outside;
        if (discriminant < 0.0) return false;
        t = outside / (-b + std::sqrt(discriminant));  // the smaller root, without cancellation
        return t <= 1.0;
    }

    ParticleRayHit hit(int index, Vec2 c, double t) const {
        ParticleRayHit h;
        h.index = index;
        h.fraction = static_cast<float>(t);
        const double px = ox_ + t * dx_, py = oy_ + t * dy_;
        h.point = Vec2{static_cast<float>(px), static_cast<float>(py)};
        double nx = px - c.x, ny = py - c.y;
        const double mx = ox_ - c.x, my = oy_ - c.y;
        if (mx * mx + my * my - r2_ < 0.0) nx = -dx_, ny = -dy_;  // started inside: against the direction
        const double norm = std::sqrt(nx * nx + ny * ny);
        if (norm > 0.0) h.normal = Vec2{static_cast<float>(nx / norm), static_cast<float>(ny / norm)};
        return h;
    }

private:
    double ox_, oy_, dx_, dy_, r2_, a_ = 0.0;
    Aabb reject_;
    bool valid_ = false;
};

// Order of ray hits: fraction as reported, then index.
struct HitKey {
    float fraction;
    int index;
    double t;
};
bool before(const HitKey& a, const HitKey& b) {
    return a.fraction < b.fraction || (a.fraction == b.fraction && a.index < b.index);
}

template <class Shape>
void collect(const World& w, const Shape& shape, std::vector<int>& out) {
    out.clear();
    forEachInside(w, shape, [&](int i) {
        out.push_back(i);
        return true;
    });
}

// Marks the particles a shape contains and removes them through removeMarked (which drops the springs
// that lose an end); returns how many.
template <class Shape>
int destroyInside(World& w, const Shape& shape) {
    std::vector<std::uint8_t> remove(static_cast<std::size_t>(w.particleCount()), 0);
    int count = 0;
    forEachInside(w, shape, [&](int i) {
        remove[static_cast<std::size_t>(i)] = 1;
        ++count;
        return true;
    });
    if (count > 0) w.impl().removeMarked(remove);
    return count;
}

}  // namespace

void World::queryAabb(const Aabb& box, ParticleQueryCallback& callback) const {
    forEachInside(*this, BoxShape{box}, [&](int i) { return callback.reportParticle(i); });
}

void World::queryAabb(const Aabb& box, std::vector<int>& out) const { collect(*this, BoxShape{box}, out); }

void World::queryCircle(Vec2 center, float radius, ParticleQueryCallback& callback) const {
    const Disc disc(center, radius);
    if (disc.valid) forEachInside(*this, disc, [&](int i) { return callback.reportParticle(i); });
}

void World::queryCircle(Vec2 center, float radius, std::vector<int>& out) const {
    out.clear();
    const Disc disc(center, radius);
    if (disc.valid) collect(*this, disc, out);
}

Status World::queryPolygon(const Vec2* vertices, int vertexCount, ParticleQueryCallback& callback) const {
    Status s = validatePolygonShape(vertices, vertexCount, "queryPolygon");
    if (!s) return s;
    forEachInside(*this, ConvexPolygon(vertices, vertexCount), [&](int i) { return callback.reportParticle(i); });
    return s;
}

Status World::queryPolygon(const Vec2* vertices, int vertexCount, std::vector<int>& out) const {
    out.clear();
    Status s = validatePolygonShape(vertices, vertexCount, "queryPolygon");
    if (s) collect(*this, ConvexPolygon(vertices, vertexCount), out);
    return s;
}

bool World::rayCastFirst(Vec2 p1, Vec2 p2, ParticleRayHit& hit) const {
    const RaySegment ray(p1, p2, 0.5f * impl_->spacing);
    if (!ray.valid()) return false;
    const Vec2* x = positions();
    const int n = particleCount();
    HitKey best{0.0f, -1, 0.0};
    for (int i = 0; i < n; ++i) {
        double t;
        if (!ray.enters(x[i], t)) continue;
        const HitKey key{static_cast<float>(t), i, t};
        if (best.index < 0 || before(key, best)) best = key;
    }
    if (best.index < 0) return false;
    hit = ray.hit(best.index, x[best.index], best.t);
    return true;
}

void World::rayCastAll(Vec2 p1, Vec2 p2, ParticleRayCallback& callback) const {
    const RaySegment ray(p1, p2, 0.5f * impl_->spacing);
    if (!ray.valid()) return;
    const Vec2* x = positions();
    const int n = particleCount();
    // Passes over the particles, each keeping the next kBatch hits in order (insertion into a fixed
    // array) after the last one reported: no allocation, and the order does not depend on the columns.
    constexpr int kBatch = 128;
    HitKey batch[kBatch];
    HitKey last{0.0f, -1, 0.0};
    bool first = true;
    for (;;) {
        int count = 0;
        for (int i = 0; i < n; ++i) {
            double t;
            if (!ray.enters(x[i], t)) continue;
            const HitKey key{static_cast<float>(t), i, t};
            if (!first && !before(last, key)) continue;          // reported in an earlier pass
            if (count == kBatch && !before(key, batch[kBatch - 1])) continue;
            int at = count < kBatch ? count++ : kBatch - 1;
            while (at > 0 && before(key, batch[at - 1])) {
                batch[at] = batch[at - 1];
                --at;
            }
            batch[at] = key;
        }
        for (int k = 0; k < count; ++k)
            if (!callback.reportHit(ray.hit(batch[k].index, x[batch[k].index], batch[k].t))) return;
        if (count < kBatch) return;
        last = batch[kBatch - 1];
        first = false;
    }
}

int World::destroyParticlesInCircle(Vec2 center, float radius) {
    const Disc disc(center, radius);
    return disc.valid ? destroyInside(*this, disc) : 0;
}

Result<int> World::destroyParticlesInPolygon(const Vec2* vertices, int vertexCount) {
    Result<int> r;
    r.status = validatePolygonShape(vertices, vertexCount, "destroyParticlesInPolygon");
    if (r.status) r.value = destroyInside(*this, ConvexPolygon(vertices, vertexCount));
    return r;
}

}  // namespace fluid
