// Particle creation, fills, stable handles across the grid's reordering, destruction, nozzles,
// and bit-identical repeat runs.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "test_scenes.h"

using namespace fluid;

namespace {
std::unique_ptr<World> tank() {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.container.enabled = true;
    def.container.box = Aabb{{0, 0}, {1, 1}};
    return testing::makeWorld(def);
}
}  // namespace

TEST_CASE("fills put particles on the lattice inside the shape", "[fluid][particles]") {
    auto w = tank();
    const int box = w->fillBox(Aabb{{0, 0}, {0.2f, 0.1f}}, FillDef{}).value;
    CHECK(box == testing::boxFillCount(0.2, 0.1, 0.02));  // 9 sites in 5 rows
    CHECK(std::fabs(box - 0.02 / 0.0004) <= 5);            // about area / spacing^2, less a partial row
    const int circle = w->fillCircle(Vec2{0.5f, 0.5f}, 0.1f, FillDef{}).value;
    CHECK(std::fabs(circle - 3.14159 * 0.01 / 0.0004) < 8);  // area / spacing^2
    const Vec2 triangle[] = {{0.0f, 0.5f}, {0.2f, 0.5f}, {0.0f, 0.7f}};
    const int tri = w->fillPolygon(triangle, 3, FillDef{}).value;
    CHECK(std::fabs(tri - 0.02 / 0.0004) <= 10);
    for (int i = box; i < box + circle; ++i) {
        const Vec2 p = w->positions()[i];
        CHECK(std::hypot(p.x - 0.5f, p.y - 0.5f) < 0.1f + 1e-6f);  // float rounding of the site
    }
}

TEST_CASE("handles follow their particle through reordering and destruction", "[fluid][particles]") {
    auto w = tank();
    REQUIRE(w->fillBox(Aabb{{0, 0}, {0.4f, 0.4f}}, FillDef{}));
    ParticleDef marked;
    marked.position = Vec2{0.7f, 0.1f};
    marked.userData = 42;
    const ParticleId id = w->createParticle(marked).value;
    const ParticleId first = w->idAt(0);
    for (int k = 0; k < 20; ++k) REQUIRE(w->step(1.0f / 60.0f));
    const int at = w->indexOf(id);
    REQUIRE(at >= 0);
    CHECK(w->userData()[at] == 42);
    const int before = w->particleCount();
    REQUIRE(w->destroyParticle(first));
    CHECK(w->particleCount() == before - 1);
    CHECK(w->indexOf(first) == -1);
    CHECK(w->userData()[w->indexOf(id)] == 42);
    CHECK_FALSE(w->destroyParticle(first));  // twice: refused
    // A recycled slot does not revive an old handle.
    ParticleDef another;
    another.position = Vec2{0.9f, 0.9f};
    const ParticleId fresh = w->createParticle(another).value;
    CHECK(fresh.slot == first.slot);
    CHECK(w->indexOf(first) == -1);
    CHECK(w->indexOf(fresh) >= 0);
    CHECK(w->destroyParticlesInBox(Aabb{{0.85f, 0.85f}, {0.95f, 0.95f}}) >= 1);
    CHECK(w->indexOf(fresh) == -1);
}

TEST_CASE("a nozzle emits rows one spacing apart at its speed", "[fluid][particles]") {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.gravity = Vec2{0, 0};
    auto w = testing::makeWorld(def);
    NozzleDef n;
    n.position = Vec2{0, 0};
    n.velocity = Vec2{2.0f, 0.0f};
    n.width = 0.1f;  // 5 particles per row
    REQUIRE(w->createNozzle(n));
    for (int k = 0; k < 30; ++k) REQUIRE(w->step(1.0f / 60.0f));
    // 0.5 s at 2 m/s = 1 m of stream = 50 rows of 5.
    CHECK(std::abs(w->particleCount() - 250) <= 5);
    NozzleDef limited = n;
    limited.position = Vec2{0, 1};
    limited.maxParticles = 12;
    REQUIRE(w->createNozzle(limited));
    for (int k = 0; k < 30; ++k) REQUIRE(w->step(1.0f / 60.0f));
    CHECK(std::abs(w->particleCount() - (500 + 12)) <= 5);
}

TEST_CASE("the same inputs give bit-identical results", "[fluid][determinism]") {
    auto run = [] {
        auto w = tank();
        MaterialDef viscous;
        viscous.viscosityBeta = 0.3f;
        w->createMaterial(viscous);
        FillDef f;
        f.material = 1;
        w->fillBox(Aabb{{0, 0}, {0.3f, 0.6f}}, FillDef{});
        w->fillCircle(Vec2{0.7f, 0.6f}, 0.1f, f);
        for (int k = 0; k < 40; ++k) w->step(k % 2 ? 1.0f / 60.0f : 1.0f / 50.0f);  // variable frames
        return w;
    };
    auto a = run();
    auto b = run();
    REQUIRE(a->particleCount() == b->particleCount());
    const std::size_t bytes = sizeof(Vec2) * static_cast<std::size_t>(a->particleCount());
    CHECK(std::memcmp(a->positions(), b->positions(), bytes) == 0);
    CHECK(std::memcmp(a->velocities(), b->velocities(), bytes) == 0);
}
