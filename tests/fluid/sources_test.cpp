// Emitters, sinks, lifetimes, the particle limit and destruction events: particles appear and go
// exactly as documented.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "test_scenes.h"

using namespace fluid;

namespace {

constexpr float kDt = 1.0f / 60.0f;

bool sameId(ParticleId a, ParticleId b) { return a.slot == b.slot && a.generation == b.generation; }

int countReason(const World& w, DestructionReason reason) {
    int n = 0;
    for (const DestructionEvent& e : w.destructionEvents()) n += e.reason == reason;
    return n;
}

}  // namespace

TEST_CASE("particles with a lifetime are destroyed once it runs out, and reported", "[fluid][sources]") {
    auto w = testing::makeWorld(testing::weightlessDef());
    ParticleDef shortLived;
    shortLived.position = Vec2{0.0f, 0.0f};
    shortLived.lifetime = 0.24f;
    shortLived.userData = 42;
    const ParticleId mortal = w->createParticle(shortLived).value;
    ParticleDef forever;
    forever.position = Vec2{1.0f, 0.0f};
    const ParticleId immortal = w->createParticle(forever).value;
    CHECK(w->remainingLifetime(w->indexOf(mortal)) == Approx(0.24));
    CHECK(std::isinf(w->remainingLifetime(w->indexOf(immortal))));

    // 0.24 s ends during the 15th frame: alive until the 16th step starts, then gone.
    for (int frame = 0; frame < 15; ++frame) REQUIRE(w->step(kDt));
    CHECK(w->indexOf(mortal) >= 0);
    CHECK(w->destructionEvents().empty());
    REQUIRE(w->step(kDt));
    CHECK(w->indexOf(mortal) == -1);
    CHECK(w->indexOf(immortal) >= 0);
    REQUIRE(w->destructionEvents().size() == 1);
    const DestructionEvent& e = w->destructionEvents()[0];
    CHECK(sameId(e.id, mortal));
    CHECK(e.userData == 42);
    CHECK(e.reason == DestructionReason::lifetime);
    // Events last until the next step starts.
    REQUIRE(w->step(kDt));
    CHECK(w->destructionEvents().empty());
}

TEST_CASE("fills, nozzles and emitters give their particles the lifetime they ask for", "[fluid][sources]") {
    auto w = testing::makeWorld(testing::weightlessDef());
    FillDef fill;
    fill.lifetime = 0.09f;
    const int filled = w->fillBox(Aabb{{0.0f, 0.0f}, {0.2f, 0.2f}}, fill).value;
    REQUIRE(filled > 50);
    for (int i = 0; i < w->particleCount(); ++i) CHECK(w->remainingLifetime(i) == Approx(0.09));
    for (int frame = 0; frame < 7; ++frame) REQUIRE(w->step(kDt));
    CHECK(w->particleCount() == 0);

    EmitterDef emitter;
    emitter.region = RegionDef::makeBox(Aabb{{2.0f, 2.0f}, {2.5f, 2.5f}});
    emitter.rate = 600.0f;
    emitter.velocity = Vec2{0.0f, -3.0f};
    emitter.lifetime = 0.5f;
    REQUIRE(w->createEmitter(emitter));
    for (int frame = 0; frame < 60; ++frame) {
        REQUIRE(w->step(kDt));
        for (int i = 0; i < w->particleCount(); ++i) {
            CHECK(w->remainingLifetime(i) > -kDt);  // expiry is checked when a step starts
            CHECK(w->remainingLifetime(i) <= 0.5 + 1e-9);
        }
    }
    // In steady state the emitter keeps about rate * lifetime particles alive.
    CHECK(w->particleCount() == Approx(600.0 * 0.5).epsilon(0.05));
}

TEST_CASE("an emitter spawns its rate, spread over its region, and repeats exactly", "[fluid][sources]") {
    auto run = [](std::vector<Vec2>& positions) {
        auto w = testing::makeWorld(testing::weightlessDef());
        EmitterDef e;
        e.region = RegionDef::makeCircle(Vec2{0.0f, 0.0f}, 0.3f);
        e.rate = 450.0f;
        e.velocity = Vec2{4.0f, 0.0f};  // carries the particles out of the region at once
        REQUIRE(w->createEmitter(e));
        for (int frame = 0; frame < 60; ++frame) REQUIRE(w->step(kDt));
        positions.assign(w->positions(), w->positions() + w->particleCount());
        return w->particleCount();
    };
    std::vector<Vec2> a, b;
    const int count = run(a);
    // One second at 450 per second; a few points land on a fresh particle and are skipped.
    CHECK(count <= 450);
    CHECK(count >= 430);
    REQUIRE(run(b) == count);
    for (std::size_t i = 0; i < a.size(); ++i) {
        CHECK(a[i].x == b[i].x);
        CHECK(a[i].y == b[i].y);
    }
}

TEST_CASE("an emitter inside fluid only fills the gaps", "[fluid][sources]") {
    WorldDef def = testing::weightlessDef();
    def.solver.substeps = 1;  // every spawn happens at the step's start
    auto w = testing::makeWorld(def);
    const Aabb box{{0.0f, 0.0f}, {0.4f, 0.4f}};
    const int filled = w->fillBox(box, FillDef{}).value;
    EmitterDef e;
    e.region = RegionDef::makeBox(box);
    e.rate = 3000.0f;
    e.stopTime = 0.5f * kDt;
    REQUIRE(w->createEmitter(e));
    w->setRenderInterpolation(true);  // keeps the positions at the step's start: where they were born
    REQUIRE(w->step(kDt));
    const int added = w->particleCount() - filled;
    // 50 tries; the lattice leaves few spots half a spacing from every site.
    CHECK(added > 0);
    CHECK(added < 25);
    std::vector<Vec2> born(static_cast<std::size_t>(w->particleCount()));
    w->interpolatedPositions(0.0f, born.data());
    float closest = 1e9f;
    for (std::size_t i = 0; i < born.size(); ++i)
        for (std::size_t j = i + 1; j < born.size(); ++j) closest = std::min(closest, length(born[j] - born[i]));
    CHECK(closest >= 0.5f * def.particleSpacing);
}

TEST_CASE("a sink over the floor lets no particle below it", "[fluid][sources]") {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.container.enabled = true;
    def.container.box = Aabb{{0.0f, -0.5f}, {1.0f, 2.0f}};
    auto w = testing::makeWorld(def);
    const int filled = w->fillBox(Aabb{{0.3f, 0.5f}, {0.7f, 0.9f}}, FillDef{}).value;
    SinkDef sink;
    sink.region = RegionDef::makeBox(Aabb{{-1.0f, -0.5f}, {2.0f, 0.0f}});
    REQUIRE(w->createSink(sink));
    int sunk = 0;
    for (int frame = 0; frame < 60; ++frame) {
        REQUIRE(w->step(kDt));
        sunk += countReason(*w, DestructionReason::sink);
        for (int i = 0; i < w->particleCount(); ++i) REQUIRE(w->positions()[i].y > -0.1f);
    }
    CHECK(sunk > filled / 2);
    CHECK(sunk + w->particleCount() == filled);
    CHECK(w->destroySink(0));
    CHECK_FALSE(w->destroySink(0));
}

TEST_CASE("the particle limit refuses or destroys the oldest, as the policy says", "[fluid][sources]") {
    SECTION("refuse") {
        WorldDef def = testing::weightlessDef();
        def.maxParticles = 100;
        auto w = testing::makeWorld(def);
        const Result<int> filled = w->fillBox(Aabb{{0.0f, 0.0f}, {1.0f, 1.0f}}, FillDef{});
        REQUIRE(filled);
        CHECK(filled.value == 100);
        CHECK(w->particleCount() == 100);
        ParticleDef one;
        const Result<ParticleId> refused = w->createParticle(one);
        CHECK_FALSE(refused);
        CHECK(refused.status.message().find("maxParticles") != std::string::npos);
        ObjectDef jelly;
        CHECK_FALSE(w->createObjectBox(Aabb{{2.0f, 0.0f}, {2.2f, 0.2f}}, jelly));
        NozzleDef nozzle;
        nozzle.position = Vec2{3.0f, 0.0f};
        REQUIRE(w->createNozzle(nozzle));
        REQUIRE(w->destroyParticle(w->idAt(0)));
        for (int frame = 0; frame < 30; ++frame) {
            REQUIRE(w->step(kDt));
            CHECK(w->particleCount() <= 100);
        }
        CHECK(w->particleCount() == 100);  // the nozzle took the one free place
    }
    SECTION("destroy oldest") {
        WorldDef def = testing::weightlessDef();
        def.maxParticles = 100;
        def.limitPolicy = ParticleLimitPolicy::destroyOldest;
        auto w = testing::makeWorld(def);
        REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.5f, 0.5f}}, FillDef{}).value == 100);
        std::vector<ParticleId> first;
        for (int i = 0; i < 100; ++i) first.push_back(w->idAt(i));
        REQUIRE(w->step(kDt));  // reorders the columns: age must not depend on index
        ParticleDef late;
        late.position = Vec2{3.0f, 3.0f};
        std::vector<ParticleId> added;
        for (int k = 0; k < 10; ++k) {
            late.position.x += 0.05f;
            added.push_back(w->createParticle(late).value);
        }
        CHECK(w->particleCount() == 100);
        for (const ParticleId& id : added) CHECK(w->indexOf(id) >= 0);
        int gone = 0;
        for (const ParticleId& id : first) gone += w->indexOf(id) < 0;
        CHECK(gone == 10);
        CHECK(countReason(*w, DestructionReason::limit) == 10);
        // The ten that went are the ten created first (the fill creates in lattice order).
        for (int k = 0; k < 10; ++k) CHECK(w->indexOf(first[static_cast<std::size_t>(k)]) == -1);
        // An object larger than the whole limit cannot fit and changes nothing.
        ObjectDef big;
        const int before = w->particleCount();
        CHECK_FALSE(w->createObjectBox(Aabb{{5.0f, 0.0f}, {6.0f, 1.0f}}, big));
        CHECK(w->particleCount() == before);
    }
}

TEST_CASE("destroy calls report user events with the particle's handle and data", "[fluid][sources]") {
    auto w = testing::makeWorld(testing::weightlessDef());
    ParticleDef d;
    d.userData = 7;
    const ParticleId id = w->createParticle(d).value;
    REQUIRE(w->destroyParticle(id));
    REQUIRE(w->destructionEvents().size() == 1);
    CHECK(sameId(w->destructionEvents()[0].id, id));
    CHECK(w->destructionEvents()[0].userData == 7);
    CHECK(w->destructionEvents()[0].reason == DestructionReason::user);
}

TEST_CASE("bad emitter and sink definitions are refused", "[fluid][sources][validation]") {
    auto w = testing::makeWorld(testing::weightlessDef());
    EmitterDef e;
    e.region = RegionDef::makeBox(Aabb{{0.0f, 0.0f}, {1.0f, 1.0f}});
    e.rate = 0.0f;
    CHECK_FALSE(w->createEmitter(e));
    e.rate = 10.0f;
    e.material = 3;
    CHECK_FALSE(w->createEmitter(e));
    e.material = 0;
    e.region = RegionDef::makeCircle(Vec2{0.0f, 0.0f}, -1.0f);
    CHECK(w->createEmitter(e).status.message().find("radius") != std::string::npos);
    e.region = RegionDef::makeBox(Aabb{{0.0f, 0.0f}, {1.0f, 1.0f}});
    e.lifetime = std::numeric_limits<float>::quiet_NaN();
    CHECK_FALSE(w->createEmitter(e));
    SinkDef s;
    s.region = RegionDef::makeBox(Aabb{{1.0f, 1.0f}, {0.0f, 0.0f}});
    CHECK_FALSE(w->createSink(s));
    CHECK_FALSE(w->destroyEmitter(5));
    ParticleDef p;
    p.lifetime = -1.0f;
    CHECK_FALSE(w->createParticle(p));
    WorldDef bad = testing::weightlessDef();
    bad.maxParticles = -1;
    CHECK_FALSE(World::create(bad));
}
