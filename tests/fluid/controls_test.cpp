// The game's controls around the solver: forces and impulses, per-material gravity, pause, run-time
// material changes, render interpolation and colour mixing.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "test_scenes.h"

using namespace fluid;

namespace {

constexpr float kDt = 1.0f / 60.0f;

std::uint64_t stateHash(const World& w) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < bytes; ++k) h = (h ^ p[k]) * 1099511628211ull;
    };
    const std::size_t n = static_cast<std::size_t>(w.particleCount());
    mix(w.positions(), n * sizeof(Vec2));
    mix(w.velocities(), n * sizeof(Vec2));
    mix(w.colors(), n * sizeof(std::uint32_t));
    const double t = w.time();
    mix(&t, sizeof t);
    return h;
}

}  // namespace

TEST_CASE("forces and impulses change a particle's velocity by F dt / m and J / m", "[fluid][controls]") {
    auto w = testing::makeWorld(testing::weightlessDef());
    ParticleDef a, b;
    a.position = Vec2{0.0f, 0.0f};
    b.position = Vec2{1.0f, 0.0f};  // far apart: no pressure between them
    const ParticleId ia = w->createParticle(a).value, ib = w->createParticle(b).value;
    const float m = w->particleMass(0);
    REQUIRE(w->applyForce(w->indexOf(ia), Vec2{2.0f, -1.0f}));
    REQUIRE(w->applyImpulse(w->indexOf(ib), Vec2{0.0f, 3.0f}));
    CHECK(w->velocities()[w->indexOf(ib)].y == Approx(3.0f / m));  // an impulse acts at once
    CHECK(w->velocities()[w->indexOf(ia)].x == 0.0f);              // a force waits for the step
    REQUIRE(w->step(kDt));
    CHECK(w->velocities()[w->indexOf(ia)].x == Approx(2.0f * kDt / m).epsilon(1e-5));
    CHECK(w->velocities()[w->indexOf(ia)].y == Approx(-1.0f * kDt / m).epsilon(1e-5));
    REQUIRE(w->step(kDt));  // a force lasts one step
    CHECK(w->velocities()[w->indexOf(ia)].x == Approx(2.0f * kDt / m).epsilon(1e-5));
    // Ranges, and bad arguments.
    REQUIRE(w->applyImpulse(0, 2, Vec2{1.0f, 0.0f}));
    CHECK_FALSE(w->applyImpulse(1, 2, Vec2{1.0f, 0.0f}));
    CHECK_FALSE(w->applyForce(-1, Vec2{1.0f, 0.0f}));
    CHECK_FALSE(w->applyForce(0, Vec2{NAN, 0.0f}));
    CHECK_FALSE(w->applyObjectImpulse(0, Vec2{1.0f, 0.0f}));
}

TEST_CASE("an impulse on an object changes its momentum by exactly that impulse", "[fluid][controls]") {
    auto w = testing::makeWorld(testing::weightlessDef());
    ObjectDef jelly;
    jelly.stiffness = 50.0f;
    const ObjectId id = w->createObjectBox(Aabb{{0.0f, 0.0f}, {0.2f, 0.2f}}, jelly).value;
    // A force over one step: momentum changes by F dt (springs and pressure are internal forces).
    // The force is large enough that a substep moves the object by far more than float's rounding of
    // its positions (at 1 mm/s the rounding of x + v dt alone loses 0.3% of the momentum per step).
    const float force = 600.0f;
    REQUIRE(w->applyObjectForce(id, Vec2{force, 0.0f}));
    REQUIRE(w->step(kDt));
    const Vec2d p1 = testing::momentum(*w);
    CHECK(p1.x == Approx(force * kDt).epsilon(1e-3));
    CHECK(std::fabs(p1.y) < 1e-3 * force * kDt);
    // An impulse: at once, exactly (every particle gets the same velocity change).
    REQUIRE(w->applyObjectImpulse(id, Vec2{0.5f, -0.25f}));
    const Vec2d p2 = testing::momentum(*w);
    CHECK(p2.x - p1.x == Approx(0.5).epsilon(1e-5));
    CHECK(p2.y - p1.y == Approx(-0.25).epsilon(1e-5));
}

TEST_CASE("gravity scale: a weightless material floats while water falls", "[fluid][controls]") {
    WorldDef def;
    def.particleSpacing = 0.02f;
    auto w = testing::makeWorld(def);
    MaterialDef balloon;
    balloon.gravityScale = 0.0f;
    const MaterialId light = w->createMaterial(balloon).value;
    ParticleDef heavy, floating;
    heavy.position = Vec2{0.0f, 0.0f};
    floating.position = Vec2{1.0f, 0.0f};
    floating.material = light;
    const ParticleId h = w->createParticle(heavy).value, f = w->createParticle(floating).value;
    for (int frame = 0; frame < 30; ++frame) REQUIRE(w->step(kDt));
    CHECK(w->velocities()[w->indexOf(h)].y == Approx(-9.81 * 0.5).epsilon(1e-3));
    CHECK(w->velocities()[w->indexOf(f)].y == 0.0f);
}

TEST_CASE("a paused world changes nothing, and resumes where it stopped", "[fluid][controls]") {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.container.enabled = true;
    def.container.box = Aabb{{0.0f, 0.0f}, {1.0f, 1.0f}};
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.3f, 0.5f}}, FillDef{}));
    for (int frame = 0; frame < 5; ++frame) REQUIRE(w->step(kDt));
    const std::uint64_t frozen = stateHash(*w);
    w->setPaused(true);
    CHECK(w->paused());
    for (int frame = 0; frame < 5; ++frame) REQUIRE(w->step(kDt));
    CHECK(stateHash(*w) == frozen);
    w->setPaused(false);
    REQUIRE(w->step(kDt));
    CHECK(stateHash(*w) != frozen);
}

TEST_CASE("a material changed at run time takes effect, a bad change is refused", "[fluid][controls]") {
    auto w = testing::makeWorld(testing::weightlessDef());
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.2f, 0.2f}}, FillDef{}));
    REQUIRE(w->step(kDt));
    CHECK(w->profile()[Pass::viscosity].runs == 0);
    MaterialDef thick = w->material(0);
    thick.viscositySigma = 5.0f;
    REQUIRE(w->setMaterial(0, thick));
    CHECK(w->material(0).viscositySigma == 5.0f);
    REQUIRE(w->step(kDt));
    CHECK(w->profile()[Pass::viscosity].runs == w->profile().substeps);
    MaterialDef bad = thick;
    bad.density = -1.0f;
    CHECK_FALSE(w->setMaterial(0, bad));
    CHECK(w->material(0).density == thick.density);
    CHECK_FALSE(w->setMaterial(9, thick));
    // A heavier material: the particle mass follows.
    thick.density = 2000.0f;
    REQUIRE(w->setMaterial(0, thick));
    CHECK(w->particleMass(0) == Approx(2000.0f * 0.02f * 0.02f));
}

TEST_CASE("render interpolation blends between the start and the end of the last step", "[fluid][controls]") {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.container.enabled = true;
    def.container.box = Aabb{{0.0f, 0.0f}, {1.0f, 1.0f}};
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.3f, 0.5f}}, FillDef{}));
    w->setRenderInterpolation(true);
    for (int frame = 0; frame < 3; ++frame) REQUIRE(w->step(kDt));
    // Where each particle was before the step, by handle (the step reorders the columns).
    std::vector<ParticleId> ids;
    std::vector<Vec2> start;
    for (int i = 0; i < w->particleCount(); ++i) {
        ids.push_back(w->idAt(i));
        start.push_back(w->positions()[i]);
    }
    REQUIRE(w->step(kDt));
    std::vector<Vec2> at0(static_cast<std::size_t>(w->particleCount())), at1 = at0, half = at0;
    w->interpolatedPositions(0.0f, at0.data());
    w->interpolatedPositions(1.0f, at1.data());
    w->interpolatedPositions(0.5f, half.data());
    for (std::size_t k = 0; k < ids.size(); ++k) {
        const int i = w->indexOf(ids[k]);
        REQUIRE(i >= 0);
        CHECK(at0[static_cast<std::size_t>(i)].x == start[k].x);
        CHECK(at0[static_cast<std::size_t>(i)].y == start[k].y);
        CHECK(at1[static_cast<std::size_t>(i)].x == w->positions()[i].x);
        CHECK(half[static_cast<std::size_t>(i)].y == Approx(0.5f * (start[k].y + w->positions()[i].y)));
    }
}

TEST_CASE("colour mixing moves touching colours together and conserves each channel", "[fluid][controls]") {
    auto w = testing::makeWorld(testing::weightlessDef());
    MaterialDef dye;
    dye.colorMixing = 20.0f;
    REQUIRE(w->setMaterial(0, dye));
    FillDef red, blue;
    red.color = 0xffff0000u;
    blue.color = 0xff0000ffu;
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.6f, 0.2f}}, red));
    REQUIRE(w->fillBox(Aabb{{0.6f, 0.0f}, {1.2f, 0.2f}}, blue));
    auto channelSum = [&](int shift) {
        long long s = 0;
        for (int i = 0; i < w->particleCount(); ++i) s += (w->colors()[i] >> shift) & 0xffu;
        return s;
    };
    const long long red0 = channelSum(16), blue0 = channelSum(0);
    for (int frame = 0; frame < 10; ++frame) REQUIRE(w->step(kDt));
    CHECK(channelSum(16) == red0);
    CHECK(channelSum(0) == blue0);
    CHECK(w->profile()[Pass::colorMixing].runs == 1);
    // Near the seam colours are mixed; far from it they are not yet.
    int mixed = 0;
    for (int i = 0; i < w->particleCount(); ++i) {
        const std::uint32_t c = w->colors()[i];
        mixed += ((c >> 16) & 0xffu) > 0 && (c & 0xffu) > 0;
    }
    CHECK(mixed > 20);
    CHECK(mixed < w->particleCount());
}
