// Springs (Clavet et al. 2005 §5): the plasticity rule on hand-worked cases, symmetric displacements,
// elastic shape recovery, viscoelastic springs forming and going, tearing, objects as handles, bad
// input, and the pass skipped when a scene has no springs.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "spring_plasticity.h"
#include "test_scenes.h"

using namespace fluid;

namespace {

// RMS distance of an object's particles from their rest shape after removing the centre-of-mass
// translation and the best rotation (2D Procrustes) [m].
double shapeError(const World& w, ObjectId id) {
    std::vector<ParticleId> ids;
    std::vector<Vec2> rest;
    REQUIRE(w.objectRestShape(id, ids, rest));
    const std::size_t n = ids.size();
    double rx = 0, ry = 0, cx = 0, cy = 0;
    std::vector<Vec2> now(n);
    for (std::size_t k = 0; k < n; ++k) {
        now[k] = w.positions()[w.indexOf(ids[k])];
        rx += rest[k].x, ry += rest[k].y, cx += now[k].x, cy += now[k].y;
    }
    rx /= n, ry /= n, cx /= n, cy /= n;
    double sxx = 0, sxy = 0;  // best angle: atan2(sum cross, sum dot)
    for (std::size_t k = 0; k < n; ++k) {
        const double ax = rest[k].x - rx, ay = rest[k].y - ry, bx = now[k].x - cx, by = now[k].y - cy;
        sxx += ax * bx + ay * by;
        sxy += ax * by - ay * bx;
    }
    const double angle = std::atan2(sxy, sxx), c = std::cos(angle), s = std::sin(angle);
    double sum = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double ax = rest[k].x - rx, ay = rest[k].y - ry;
        const double dx = (now[k].x - cx) - (c * ax - s * ay), dy = (now[k].y - cy) - (s * ax + c * ay);
        sum += dx * dx + dy * dy;
    }
    return std::sqrt(sum / n);
}

WorldDef zeroGravity() {
    WorldDef d;
    d.particleSpacing = 0.02f;
    d.gravity = Vec2{0.0f, 0.0f};
    return d;
}

}  // namespace

TEST_CASE("plastic rest length follows Algorithm 4 on hand-worked cases", "[fluid][springs]") {
    Plasticity p;
    p.yieldStretch = 0.1f;
    p.rateStretch = 2.0f;
    p.yieldCompression = 0.2f;
    p.rateCompression = 5.0f;
    const float dt = 0.1f;
    // Stretch beyond yield: L = 1, r = 1.2, tolerable 0.1: L += 0.1 * 2 * (1.2 - 1 - 0.1) = 0.02.
    CHECK(updateRestLength(1.0f, 1.2f, p, dt) == Approx(1.02f));
    // Within yield either way: unchanged.
    CHECK(updateRestLength(1.0f, 1.05f, p, dt) == 1.0f);
    CHECK(updateRestLength(1.0f, 0.85f, p, dt) == 1.0f);
    // Compression beyond its own yield: r = 0.7, tolerable 0.2: L -= 0.1 * 5 * (1 - 0.2 - 0.7) = 0.05.
    CHECK(updateRestLength(1.0f, 0.7f, p, dt) == Approx(0.95f));
    // Rate 0: never yields.
    Plasticity rigid;
    CHECK(updateRestLength(0.5f, 0.9f, rigid, dt) == 0.5f);
}

TEST_CASE("spring displacements are symmetric: a jelly's momentum is conserved in zero gravity", "[fluid][springs]") {
    auto w = testing::makeWorld(zeroGravity());
    ObjectDef jelly;
    jelly.stiffness = 15.0f;
    const ObjectId id = w->createObjectBox(Aabb{{0, 0}, {0.3f, 0.2f}}, jelly).value;
    REQUIRE(w->objectInfo(id).value.springCount > 0);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-0.5f, 0.5f);
    for (int i = 0; i < w->particleCount(); ++i) REQUIRE(w->setVelocity(i, Vec2{u(rng), u(rng)}));
    const Vec2d p0 = testing::momentum(*w);
    for (int k = 0; k < 60; ++k) REQUIRE(w->step(1.0f / 60.0f));
    const Vec2d p1 = testing::momentum(*w);
    const double scale = 0.5 * w->particleCount() * w->particleMass(0);
    CHECK(std::fabs(p1.x - p0.x) < 1e-4 * scale);
    CHECK(std::fabs(p1.y - p0.y) < 1e-4 * scale);
    CHECK(w->profile()[Pass::springs].runs == w->profile().substeps);
}

TEST_CASE("an elastic jelly dropped on the floor settles back to its shape", "[fluid][springs]") {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.container.enabled = true;
    def.container.box = Aabb{{0, 0}, {2, 2}};
    auto w = testing::makeWorld(def);
    ObjectDef jelly;
    jelly.stiffness = 25.0f;  // m^2/s^2: sags by a strain of about g 0.3 m / 50 = 6% under its weight
    const float size = 0.3f;
    const ObjectId id = w->createObjectBox(Aabb{{0.85f, 0.6f}, {0.85f + size, 0.6f + size}}, jelly).value;
    double worstWhileBouncing = 0.0;
    for (int k = 0; k < 240; ++k) {
        REQUIRE(w->step(1.0f / 60.0f));
        worstWhileBouncing = std::max(worstWhileBouncing, shapeError(*w, id));
    }
    const double error = shapeError(*w, id);
    INFO("RMS shape error " << error << " m after 4 s (largest while bouncing " << worstWhileBouncing << " m)");
    CHECK(worstWhileBouncing > 0.003);  // it did deform on impact
    CHECK(error < 0.05 * size);
    CHECK(w->objectInfo(id).value.centerOfMass.y < 0.2f);  // it is resting on the floor
}

TEST_CASE("viscoelastic springs form between neighbours and go once their rest length passes h", "[fluid][springs]") {
    auto w = testing::makeWorld(zeroGravity());
    MaterialDef goo;
    goo.springStiffness = 1.5f;
    goo.yieldRatio = 0.1f;
    goo.plasticity = 2.0f;
    const MaterialId gooId = w->createMaterial(goo).value;
    FillDef f;
    f.material = gooId;
    REQUIRE(w->fillBox(Aabb{{0, 0}, {0.4f, 0.2f}}, f));
    REQUIRE(w->springCount() == 0);
    REQUIRE(w->step(1.0f / 60.0f));
    const int formed = w->springCount();
    CHECK(formed > 5 * w->particleCount());  // about ten neighbours each within h
    // Stretch slowly: left half moves left, right half right, at 0.5 m/s.
    for (int k = 0; k < 90; ++k) {
        for (int i = 0; i < w->particleCount(); ++i) {
            const Vec2 p = w->positions()[i];
            const Vec2 v = w->velocities()[i];
            REQUIRE(w->setVelocity(i, Vec2{p.x < 0.2f ? std::min(v.x, -0.5f) : std::max(v.x, 0.5f), v.y}));
        }
        REQUIRE(w->step(1.0f / 60.0f));
    }
    INFO("springs formed " << formed << ", after stretching " << w->springCount());
    CHECK(w->springCount() < formed);  // the springs across the gap went
    // The halves are apart: no particle is near the middle any more.
    int middle = 0;
    for (int i = 0; i < w->particleCount(); ++i) middle += std::fabs(w->positions()[i].x - 0.2f) < 0.2f;
    CHECK(middle == 0);
}

TEST_CASE("a tearable jelly pulled apart breaks its springs and the pieces separate", "[fluid][springs]") {
    auto w = testing::makeWorld(zeroGravity());
    ObjectDef jelly;
    jelly.stiffness = 10.0f;
    jelly.breakRatio = 1.3f;
    const ObjectId id = w->createObjectBox(Aabb{{0, 0}, {0.6f, 0.1f}}, jelly).value;
    const int springs0 = w->objectInfo(id).value.springCount;
    for (int k = 0; k < 60; ++k) {
        // Both ends held and pulled outwards at 1 m/s, like two grabbing bodies.
        for (int i = 0; i < w->particleCount(); ++i) {
            const Vec2 p = w->positions()[i];
            if (p.x < 0.05f || p.x > 0.55f + 0.0f * k) REQUIRE(w->setVelocity(i, Vec2{p.x < 0.3f ? -1.0f : 1.0f, 0.0f}));
        }
        REQUIRE(w->step(1.0f / 60.0f));
    }
    const int springs1 = w->objectInfo(id).value.springCount;
    INFO("springs " << springs0 << " -> " << springs1);
    CHECK(springs1 < springs0);
    // A gap wider than h opened somewhere along the bar.
    std::vector<float> xs;
    for (int i = 0; i < w->particleCount(); ++i) xs.push_back(w->positions()[i].x);
    std::sort(xs.begin(), xs.end());
    float gap = 0.0f;
    for (std::size_t k = 1; k < xs.size(); ++k) gap = std::max(gap, xs[k] - xs[k - 1]);
    CHECK(gap > w->interactionRadius());
}

TEST_CASE("objects are handles: info, and destroy takes their particles and springs", "[fluid][springs]") {
    auto w = testing::makeWorld(zeroGravity());
    ObjectDef a;
    const ObjectId first = w->createObjectCircle(Vec2{0, 0}, 0.1f, a).value;
    const ObjectId second = w->createObjectBox(Aabb{{0.5f, 0}, {0.7f, 0.2f}}, a).value;
    const Vec2 triangle[] = {{1, 0}, {1.2f, 0}, {1, 0.2f}};
    const ObjectId third = w->createObjectPolygon(triangle, 3, a).value;
    REQUIRE(w->fillBox(Aabb{{2, 0}, {2.2f, 0.2f}}, FillDef{}));  // plain fluid, no object
    const ObjectInfo info = w->objectInfo(second).value;
    const int blockParticles = testing::boxFillCount(0.2, 0.2, 0.02);
    CHECK(info.particleCount == blockParticles);
    // The block's centre lies within half a lattice site (0.011 m) of the box's.
    CHECK(info.centerOfMass.x == Approx(0.6f).margin(0.011));
    CHECK(info.centerOfMass.y == Approx(0.1f).margin(0.011));
    CHECK(info.springCount > 0);
    const int particles = w->particleCount(), springs = w->springCount();
    REQUIRE(w->destroyObject(second));
    CHECK(w->particleCount() == particles - blockParticles);
    CHECK(w->springCount() == springs - info.springCount);
    CHECK_FALSE(w->objectInfo(second));
    CHECK_FALSE(w->destroyObject(second));
    CHECK(w->objectInfo(first).value.particleCount > 0);
    CHECK(w->objectInfo(third).value.particleCount > 0);
    // Destroying single particles takes their springs too.
    const int before = w->springCount();
    REQUIRE(w->destroyParticle(w->idAt(0)));
    CHECK(w->springCount() < before);
    // Springs never join particles of different objects.
    for (int k = 0; k < 5; ++k) REQUIRE(w->step(1.0f / 60.0f));
    CHECK(w->objectInfo(first).value.springCount + w->objectInfo(third).value.springCount == w->springCount());
}

TEST_CASE("bad spring input is rejected and changes nothing", "[fluid][springs][validation]") {
    auto w = testing::makeWorld(zeroGravity());
    auto rejects = [&](auto change, const char* field) {
        ObjectDef d;
        change(d);
        const int particles = w->particleCount(), springs = w->springCount();
        auto r = w->createObjectBox(Aabb{{0, 0}, {0.2f, 0.2f}}, d);
        INFO(r.status.message());
        REQUIRE_FALSE(r);
        CHECK(r.status.message().find(field) != std::string::npos);
        CHECK(w->particleCount() == particles);
        CHECK(w->springCount() == springs);
    };
    rejects([](ObjectDef& d) { d.stiffness = -1.0f; }, "stiffness");
    rejects([](ObjectDef& d) { d.yieldRatio = 1.0f; }, "yieldRatio");
    rejects([](ObjectDef& d) { d.yieldRatio = -0.1f; }, "yieldRatio");
    rejects([](ObjectDef& d) { d.plasticity = -2.0f; }, "plasticity");
    rejects([](ObjectDef& d) { d.stiffness = std::numeric_limits<float>::quiet_NaN(); }, "stiffness");
    rejects([](ObjectDef& d) { d.breakRatio = 0.5f; }, "breakRatio");
    rejects([](ObjectDef& d) { d.material = 7; }, "material");
    auto tiny = w->createObjectBox(Aabb{{0, 0}, {0.03f, 0.03f}}, ObjectDef{});
    CHECK_FALSE(tiny);
    CHECK(tiny.status.message().find("at least 3") != std::string::npos);
    MaterialDef goo;
    goo.springStiffness = -3.0f;
    CHECK_FALSE(w->createMaterial(goo));
    goo.springStiffness = 1.0f;
    goo.yieldRatio = 1.5f;
    CHECK_FALSE(w->createMaterial(goo));
    goo.yieldRatio = 0.1f;
    goo.plasticity = -1.0f;
    CHECK_FALSE(w->createMaterial(goo));
    CHECK(w->materialCount() == 1);
}

TEST_CASE("viscoelastic springs join different objects only when the material says so", "[fluid][springs]") {
    // Two touching blobs of goo: springs form inside each; across the seam only when allowed.
    auto springsAfterOneStep = [](bool across) {
        auto w = testing::makeWorld(zeroGravity());
        MaterialDef goo;
        goo.springStiffness = 1.0f;
        goo.springsAcrossObjects = across;
        ObjectDef blob;
        blob.material = w->createMaterial(goo).value;
        REQUIRE(w->createObjectBox(Aabb{{0, 0}, {0.2f, 0.2f}}, blob));
        REQUIRE(w->createObjectBox(Aabb{{0.2f, 0}, {0.4f, 0.2f}}, blob));
        REQUIRE(w->step(1.0f / 60.0f));
        return w->springCount();
    };
    const int within = springsAfterOneStep(false), across = springsAfterOneStep(true);
    INFO("springs: objects kept apart " << within << ", joined " << across);
    // The seam has 10 rows of particles, each within h of a few across it.
    CHECK(across - within >= 50);
}
