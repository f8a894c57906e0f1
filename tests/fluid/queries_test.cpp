// Spatial queries (box, circle, convex polygon, ray casts) against brute force over the particles on a
// stepped dam break, early stops, bad input, and the shape destroys with the springs they take along.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "test_scenes.h"
#include "world_impl.h"

using namespace fluid;

namespace {

// A dam break: a 1.0 x 1.0 m block (2,465 particles) in a 3 x 2 m tank, 20 frames in.
std::unique_ptr<World> damBreak() {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.container.enabled = true;
    def.container.box = Aabb{{0, 0}, {3, 2}};
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0, 0}, {1.0f, 1.0f}}, FillDef{}));
    for (int k = 0; k < 20; ++k) REQUIRE(w->step(1.0f / 60.0f));
    return w;
}

// Collects reports; stops after `limit` of them.
struct Collector : ParticleQueryCallback {
    std::vector<int> found;
    int limit = std::numeric_limits<int>::max();
    bool reportParticle(int index) override {
        found.push_back(index);
        return static_cast<int>(found.size()) < limit;
    }
};

struct RayCollector : ParticleRayCallback {
    std::vector<ParticleRayHit> hits;
    int limit = std::numeric_limits<int>::max();
    bool reportHit(const ParticleRayHit& hit) override {
        hits.push_back(hit);
        return static_cast<int>(hits.size()) < limit;
    }
};

// Brute-force membership, each shape's plain definition.
std::vector<int> bruteBox(const World& w, const Aabb& b) {
    std::vector<int> out;
    for (int i = 0; i < w.particleCount(); ++i) {
        const Vec2 x = w.positions()[i];
        if (x.x >= b.lower.x && x.x <= b.upper.x && x.y >= b.lower.y && x.y <= b.upper.y) out.push_back(i);
    }
    return out;
}
std::vector<int> bruteCircle(const World& w, Vec2 c, float r) {
    std::vector<int> out;
    for (int i = 0; i < w.particleCount(); ++i) {
        const float dx = w.positions()[i].x - c.x, dy = w.positions()[i].y - c.y;
        if (dx * dx + dy * dy <= r * r) out.push_back(i);
    }
    return out;
}
// Inside a convex polygon of either winding: on one side of every edge (or on it).
std::vector<int> brutePolygon(const World& w, const std::vector<Vec2>& v) {
    std::vector<int> out;
    const int n = static_cast<int>(v.size());
    for (int i = 0; i < w.particleCount(); ++i) {
        const Vec2 x = w.positions()[i];
        int left = 0, right = 0;
        for (int k = 0; k < n; ++k) {
            const float side = cross(v[(k + 1) % n] - v[k], x - v[k]);
            left += side > 0.0f;
            right += side < 0.0f;
        }
        if (left == 0 || right == 0) out.push_back(i);
    }
    return out;
}

// A random convex polygon: 3..8 points at sorted random angles on a circle, either winding.
std::vector<Vec2> randomPolygon(std::mt19937& rng) {
    std::uniform_real_distribution<float> cx(-0.2f, 2.5f), cy(-0.2f, 1.2f), rad(0.02f, 0.6f), ang(0.0f, 6.2831853f);
    std::uniform_int_distribution<int> count(3, 8);
    const Vec2 c{cx(rng), cy(rng)};
    const float r = rad(rng);
    std::vector<float> angles(static_cast<std::size_t>(count(rng)));
    for (float& a : angles) a = ang(rng);
    std::sort(angles.begin(), angles.end());
    std::vector<Vec2> v;
    for (float a : angles) v.push_back(c + r * Vec2{std::cos(a), std::sin(a)});
    if (rng() % 2) std::reverse(v.begin(), v.end());
    return v;
}

// Where the segment p1 -> p2 enters the disc (c, r), by the textbook quadratic in long double; t = 0
// when p1 is inside. False when it misses or the segment ends first.
bool bruteDiscHit(Vec2 p1, Vec2 p2, Vec2 c, float r, long double& t) {
    const long double dx = (long double)p2.x - p1.x, dy = (long double)p2.y - p1.y;
    const long double mx = (long double)p1.x - c.x, my = (long double)p1.y - c.y;
    const long double a = dx * dx + dy * dy, b = 2 * (mx * dx + my * dy), k = mx * mx + my * my - (long double)r * r;
    if (k < 0) return t = 0, true;
    const long double disc = b * b - 4 * a * k;
    if (disc < 0 || b >= 0) return false;
    t = (-b - std::sqrt(disc)) / (2 * a);
    return t >= 0 && t <= 1;
}

// Every hit (index, fraction) by brute force, sorted by fraction then index.
std::vector<std::pair<long double, int>> bruteRay(const World& w, Vec2 p1, Vec2 p2) {
    std::vector<std::pair<long double, int>> hits;
    for (int i = 0; i < w.particleCount(); ++i) {
        long double t;
        if (bruteDiscHit(p1, p2, w.positions()[i], 0.5f * w.spacing(), t)) hits.emplace_back(t, i);
    }
    std::sort(hits.begin(), hits.end());
    return hits;
}

// A reported hit agrees with geometry: point on the segment at its fraction, unit normal, and (outside
// start) the point on the disc with the normal pointing out of it.
void checkHitGeometry(const World& w, Vec2 p1, Vec2 p2, const ParticleRayHit& h) {
    const Vec2 expected = p1 + h.fraction * (p2 - p1);
    CHECK(length(h.point - expected) < 1e-5f);
    CHECK(std::fabs(length(h.normal) - 1.0f) < 1e-5f);
    const Vec2 c = w.positions()[h.index];
    const float r = 0.5f * w.spacing();
    if (h.fraction > 0.0f) {
        CHECK(std::fabs(length(h.point - c) - r) < 1e-5f * (1.0f + length(c)));
        CHECK(length(h.normal - (1.0f / r) * (h.point - c)) < 1e-3f);
    } else {
        const Vec2 d = (1.0f / length(p2 - p1)) * (p2 - p1);
        CHECK(length(h.normal + d) < 1e-5f);
    }
}

}  // namespace

TEST_CASE("box, circle and polygon queries find exactly the brute-force particles", "[fluid][queries]") {
    auto w = damBreak();
    REQUIRE(w->particleCount() > 2000);
    std::mt19937 rng(2024);
    std::uniform_real_distribution<float> ux(-0.2f, 2.5f), uy(-0.2f, 1.2f), size(0.0f, 0.8f);
    int nonEmpty = 0;
    std::vector<int> out{7, 7, 7};  // stale content: the overloads clear it
    for (int k = 0; k < 200; ++k) {
        const Vec2 lower{ux(rng), uy(rng)};
        const Aabb box{lower, lower + Vec2{size(rng), size(rng)}};
        Collector cb;
        w->queryAabb(box, cb);
        const std::vector<int> expected = bruteBox(*w, box);
        CHECK(cb.found == expected);
        w->queryAabb(box, out);
        CHECK(out == expected);
        nonEmpty += !expected.empty();

        const Vec2 c{ux(rng), uy(rng)};
        const float r = size(rng);
        Collector circle;
        w->queryCircle(c, r, circle);
        CHECK(circle.found == bruteCircle(*w, c, r));
        w->queryCircle(c, r, out);
        CHECK(out == circle.found);

        const std::vector<Vec2> poly = randomPolygon(rng);
        Collector polygon;
        REQUIRE(w->queryPolygon(poly.data(), static_cast<int>(poly.size()), polygon));
        CHECK(polygon.found == brutePolygon(*w, poly));
        REQUIRE(w->queryPolygon(poly.data(), static_cast<int>(poly.size()), out));
        CHECK(out == polygon.found);
    }
    CHECK(nonEmpty > 50);  // the shapes do hit the fluid
}

TEST_CASE("a query callback returning false gets exactly one report", "[fluid][queries]") {
    auto w = damBreak();
    const Aabb all{{-1, -1}, {4, 3}};
    Collector box, circle, polygon;
    box.limit = circle.limit = polygon.limit = 1;
    w->queryAabb(all, box);
    w->queryCircle(Vec2{0.5f, 0.3f}, 0.4f, circle);
    const Vec2 tri[] = {{-1, -1}, {4, -1}, {-1, 3}};
    REQUIRE(w->queryPolygon(tri, 3, polygon));
    CHECK(box.found.size() == 1);
    CHECK(circle.found.size() == 1);
    CHECK(polygon.found.size() == 1);
    CHECK(box.found[0] == 0);  // increasing index order: the first particle inside
    CHECK(circle.found[0] == bruteCircle(*w, Vec2{0.5f, 0.3f}, 0.4f).front());
}

TEST_CASE("degenerate shapes find nothing and bad polygons are errors", "[fluid][queries]") {
    auto w = damBreak();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<int> out;
    w->queryAabb(Aabb{{1, 1}, {0, 0}}, out);  // lower > upper
    CHECK(out.empty());
    w->queryAabb(Aabb{{nan, 0}, {1, 1}}, out);
    CHECK(out.empty());
    w->queryCircle(Vec2{0.5f, 0.2f}, -1.0f, out);
    CHECK(out.empty());
    w->queryCircle(Vec2{nan, 0.2f}, 1.0f, out);
    CHECK(out.empty());
    w->queryCircle(Vec2{0.5f, 0.2f}, std::numeric_limits<float>::infinity(), out);
    CHECK(out.empty());
    Collector cb;
    const Vec2 dart[] = {{0, 0}, {1, 0.5f}, {2, 0}, {1, 2}};  // non-convex
    const Vec2 bad[] = {{0, 0}, {nan, 0}, {0, 1}};
    const Vec2 line[] = {{0, 0}, {1, 1}, {2, 2}};
    CHECK_FALSE(w->queryPolygon(nullptr, 3, cb));
    CHECK_FALSE(w->queryPolygon(dart, 2, cb));
    CHECK_FALSE(w->queryPolygon(dart, -4, cb));
    CHECK_FALSE(w->queryPolygon(bad, 3, cb));
    CHECK_FALSE(w->queryPolygon(line, 3, cb));
    const Status s = w->queryPolygon(dart, 4, cb);
    CHECK_FALSE(s);
    CHECK(s.message().find("convex") != std::string::npos);
    CHECK(cb.found.empty());
    out = {1, 2};
    CHECK_FALSE(w->queryPolygon(dart, 4, out));
    CHECK(out.empty());
}

TEST_CASE("ray casts agree with the analytic brute-force disc hits", "[fluid][queries]") {
    auto w = damBreak();
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> ux(-0.3f, 3.0f), uy(-0.2f, 1.3f);
    int hitRays = 0;
    for (int k = 0; k < 150; ++k) {
        const Vec2 p1{ux(rng), uy(rng)}, p2{ux(rng), uy(rng)};
        const auto expected = bruteRay(*w, p1, p2);
        ParticleRayHit first;
        const bool hit = w->rayCastFirst(p1, p2, first);
        REQUIRE(hit == !expected.empty());
        RayCollector all;
        w->rayCastAll(p1, p2, all);
        REQUIRE(all.hits.size() == expected.size());
        if (!hit) continue;
        ++hitRays;
        CHECK(first.index == expected.front().second);
        CHECK(std::fabs(first.fraction - double(expected.front().first)) <=
              1e-5 * std::max(1.0, double(expected.front().first)));
        checkHitGeometry(*w, p1, p2, first);
        std::set<int> got, want;
        for (std::size_t h = 0; h < all.hits.size(); ++h) {
            got.insert(all.hits[h].index);
            want.insert(expected[h].second);
            CHECK(std::fabs(all.hits[h].fraction - double(expected[h].first)) < 1e-5);
            if (h > 0) {  // strictly increasing (fraction, index)
                const ParticleRayHit &a = all.hits[h - 1], &b = all.hits[h];
                CHECK((a.fraction < b.fraction || (a.fraction == b.fraction && a.index < b.index)));
            }
        }
        CHECK(got == want);
        CHECK(all.hits.front().index == first.index);
        checkHitGeometry(*w, p1, p2, all.hits.back());
    }
    CHECK(hitRays > 50);
}

TEST_CASE("rayCastAll orders more hits than one batch, and stops when asked", "[fluid][queries]") {
    WorldDef def;
    def.particleSpacing = 0.02f;
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0, 0}, {4.0f, 0.1f}}, FillDef{}));  // about 200 discs along its length
    const Vec2 p1{4.1f, 0.05f}, p2{-0.1f, 0.047f};                // right to left, slightly tilted
    const auto expected = bruteRay(*w, p1, p2);
    REQUIRE(expected.size() > 150);  // more than one batch of 128
    RayCollector all;
    w->rayCastAll(p1, p2, all);
    REQUIRE(all.hits.size() == expected.size());
    for (std::size_t h = 0; h < expected.size(); ++h) {
        CHECK(all.hits[h].index == expected[h].second);  // no ties: the exact brute-force order
        CHECK(std::fabs(all.hits[h].fraction - double(expected[h].first)) < 1e-5);
    }
    RayCollector some;
    some.limit = 130;
    w->rayCastAll(p1, p2, some);
    CHECK(some.hits.size() == 130);
}

TEST_CASE("rays that miss, start inside a disc, or are degenerate", "[fluid][queries]") {
    auto w = damBreak();
    ParticleRayHit hit;
    hit.index = -7;
    RayCollector all;
    CHECK_FALSE(w->rayCastFirst(Vec2{-0.5f, 1.9f}, Vec2{2.9f, 1.8f}, hit));  // above the water
    w->rayCastAll(Vec2{-0.5f, 1.9f}, Vec2{2.9f, 1.8f}, all);
    CHECK(all.hits.empty());
    CHECK(hit.index == -7);
    // From a particle's centre, straight up.
    const int i = 1234;
    const Vec2 c = w->positions()[i];
    REQUIRE(w->rayCastFirst(c, c + Vec2{0.0f, 0.5f}, hit));
    CHECK(hit.fraction == 0.0f);
    CHECK(hit.index == bruteRay(*w, c, c + Vec2{0.0f, 0.5f}).front().second);
    CHECK(std::fabs(hit.normal.x) < 1e-6f);
    CHECK(hit.normal.y == Approx(-1.0f));
    CHECK(hit.point.x == c.x);
    CHECK(hit.point.y == c.y);
    // Zero length and non-finite: nothing.
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    CHECK_FALSE(w->rayCastFirst(c, c, hit));
    CHECK_FALSE(w->rayCastFirst(Vec2{nan, 0.1f}, Vec2{1, 0.1f}, hit));
    CHECK_FALSE(w->rayCastFirst(Vec2{0, 0.1f}, Vec2{inf, 0.1f}, hit));
    w->rayCastAll(c, c, all);
    w->rayCastAll(Vec2{0, 0.1f}, Vec2{nan, nan}, all);
    CHECK(all.hits.empty());
}

namespace {
// A tank with fluid and an elastic object side by side, for the destroys.
std::unique_ptr<World> fluidAndJelly() {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.container.enabled = true;
    def.container.box = Aabb{{0, 0}, {2, 2}};
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0, 0}, {0.6f, 0.3f}}, FillDef{}));
    REQUIRE(w->createObjectBox(Aabb{{0.6f, 0.0f}, {1.0f, 0.3f}}, ObjectDef{}));
    for (int k = 0; k < 5; ++k) REQUIRE(w->step(1.0f / 60.0f));
    REQUIRE(w->springCount() > 100);
    return w;
}

// Destroys with `destroy`, which returns its count, and checks it against the `inside` set: exactly
// those particles go, the others keep handle and position, and exactly the springs touching them go.
template <class Destroy>
void checkDestroy(World& w, const std::vector<int>& inside, Destroy destroy) {
    const int n = w.particleCount();
    std::vector<ParticleId> ids;
    std::vector<Vec2> positions(w.positions(), w.positions() + n);
    std::set<std::uint32_t> gone;
    for (int i = 0; i < n; ++i) ids.push_back(w.idAt(i));
    for (int i : inside) gone.insert(ids[static_cast<std::size_t>(i)].slot);
    const SpringStore& springs = w.impl().springs;
    std::multiset<std::pair<std::uint32_t, std::uint32_t>> kept;
    int touching = 0;
    for (int k = 0; k < springs.size(); ++k) {
        const std::uint32_t a = springs.slotA[k], b = springs.slotB[k];
        if (gone.count(a) || gone.count(b)) ++touching;
        else kept.insert({std::min(a, b), std::max(a, b)});
    }
    const int springsBefore = w.springCount();
    REQUIRE(!inside.empty());
    REQUIRE(touching > 0);

    CHECK(destroy() == static_cast<int>(inside.size()));
    CHECK(w.particleCount() == n - static_cast<int>(inside.size()));
    for (int i = 0; i < n; ++i) {
        const int at = w.indexOf(ids[static_cast<std::size_t>(i)]);
        if (gone.count(ids[static_cast<std::size_t>(i)].slot)) {
            CHECK(at == -1);
        } else {
            REQUIRE(at >= 0);
            CHECK(w.positions()[at].x == positions[static_cast<std::size_t>(i)].x);
            CHECK(w.positions()[at].y == positions[static_cast<std::size_t>(i)].y);
        }
    }
    CHECK(w.springCount() == springsBefore - touching);
    std::multiset<std::pair<std::uint32_t, std::uint32_t>> after;
    for (int k = 0; k < springs.size(); ++k)
        after.insert({std::min(springs.slotA[k], springs.slotB[k]), std::max(springs.slotA[k], springs.slotB[k])});
    CHECK(after == kept);
}
}  // namespace

TEST_CASE("destroying particles in a circle removes exactly those inside and their springs", "[fluid][queries]") {
    auto w = fluidAndJelly();
    const Vec2 c{0.62f, 0.12f};
    const float r = 0.15f;  // across the fluid and the jelly
    checkDestroy(*w, bruteCircle(*w, c, r), [&] { return w->destroyParticlesInCircle(c, r); });
    CHECK(w->destroyParticlesInCircle(c, r) == 0);  // nothing left there
    const int n = w->particleCount();
    CHECK(w->destroyParticlesInCircle(Vec2{std::nanf(""), 0}, 1.0f) == 0);
    CHECK(w->destroyParticlesInCircle(c, -1.0f) == 0);
    CHECK(w->particleCount() == n);
    REQUIRE(w->step(1.0f / 60.0f));  // the world steps on after the removal
}

TEST_CASE("destroying particles in a polygon removes exactly those inside and their springs", "[fluid][queries]") {
    auto w = fluidAndJelly();
    const std::vector<Vec2> quad = {{0.9f, 0.35f}, {0.5f, 0.3f}, {0.45f, 0.05f}, {0.95f, 0.0f}};  // clockwise
    const std::vector<int> inside = brutePolygon(*w, quad);
    checkDestroy(*w, inside, [&] {
        Result<int> r = w->destroyParticlesInPolygon(quad.data(), 4);
        REQUIRE(r);
        return r.value;
    });
    const int n = w->particleCount(), springs = w->springCount();
    const Vec2 dart[] = {{0, 0}, {1, 0.5f}, {2, 0}, {1, 2}};
    Result<int> bad = w->destroyParticlesInPolygon(dart, 4);
    CHECK_FALSE(bad);
    CHECK(bad.status.message().find("destroyParticlesInPolygon") != std::string::npos);
    CHECK_FALSE(w->destroyParticlesInPolygon(nullptr, 5));
    CHECK_FALSE(w->destroyParticlesInPolygon(dart, 0));
    CHECK(w->particleCount() == n);
    CHECK(w->springCount() == springs);
    REQUIRE(w->step(1.0f / 60.0f));
}
