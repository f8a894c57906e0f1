// Every rejected input is rejected with a message naming the field, and leaves the world unchanged.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "test_scenes.h"

using namespace fluid;

namespace {
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

void requireRejected(const Status& s, const std::string& field) {
    INFO("message: " << s.message());
    REQUIRE_FALSE(s.isOk());
    CHECK(s.message().find(field) != std::string::npos);
}
}  // namespace

TEST_CASE("bad world defs are rejected naming the field", "[fluid][validation]") {
    auto rejects = [](auto change, const char* field) {
        WorldDef d;
        change(d);
        auto r = World::create(d);
        requireRejected(r.status, field);
        CHECK(r.value == nullptr);
    };
    rejects([](WorldDef& d) { d.particleSpacing = 0.0f; }, "particleSpacing");
    rejects([](WorldDef& d) { d.particleSpacing = -1.0f; }, "particleSpacing");
    rejects([](WorldDef& d) { d.particleSpacing = kNaN; }, "particleSpacing");
    rejects([](WorldDef& d) { d.interactionRadius = 0.001f; }, "interactionRadius");
    rejects([](WorldDef& d) { d.gravity.y = kInf; }, "gravity.y");
    rejects([](WorldDef& d) { d.origin.x = std::nan(""); }, "origin.x");
    rejects([](WorldDef& d) { d.solver.substeps = -1; }, "substeps");
    rejects([](WorldDef& d) { d.solver.maxSubsteps = 0; }, "maxSubsteps");
    rejects([](WorldDef& d) { d.solver.relaxationIterations = 0; }, "relaxationIterations");
    rejects([](WorldDef& d) { d.solver.targetDensityError = 0.0f; }, "targetDensityError");
    rejects([](WorldDef& d) { d.solver.stabilityLimit = kNaN; }, "stabilityLimit");
    rejects([](WorldDef& d) { d.solver.stiffnessScale = 0.0f; }, "stiffnessScale");
    rejects([](WorldDef& d) { d.solver.maxMoveFraction = -0.1f; }, "maxMoveFraction");
    rejects([](WorldDef& d) { d.container.enabled = true; d.container.box = Aabb{{0, 0}, {0.01f, 1}}; }, "container.box");
    rejects([](WorldDef& d) { d.container.enabled = true; d.container.box = Aabb{{0, 0}, {1, 1}}; d.container.friction = -1; },
            "container.friction");
}

TEST_CASE("bad material defs are rejected and add no material", "[fluid][validation]") {
    auto w = testing::makeWorld(WorldDef{});
    auto rejects = [&](auto change, const char* field) {
        MaterialDef m;
        change(m);
        requireRejected(w->createMaterial(m).status, field);
        CHECK(w->materialCount() == 1);
    };
    rejects([](MaterialDef& m) { m.density = 0.0f; }, "density");
    rejects([](MaterialDef& m) { m.stiffness = -5.0f; }, "stiffness");
    rejects([](MaterialDef& m) { m.stiffness = kNaN; }, "stiffness");
    rejects([](MaterialDef& m) { m.nearStiffnessRatio = -0.1f; }, "nearStiffnessRatio");
    rejects([](MaterialDef& m) { m.restDensity = kInf; }, "restDensity");
    rejects([](MaterialDef& m) { m.viscositySigma = -1.0f; }, "viscositySigma");
    rejects([](MaterialDef& m) { m.viscosityBeta = kNaN; }, "viscosityBeta");
    rejects([](MaterialDef& m) { m.friction = -0.5f; }, "friction");
}

TEST_CASE("bad particles, fills, nozzles and steps are rejected and change nothing", "[fluid][validation]") {
    auto w = testing::makeWorld(WorldDef{});
    const int filled = testing::boxFillCount(0.2, 0.2, 0.02);
    REQUIRE(w->fillBox(Aabb{{0, 0}, {0.2f, 0.2f}}, FillDef{}).value == filled);
    const Vec2 before = w->positions()[37];

    ParticleDef p;
    p.position.x = kNaN;
    requireRejected(w->createParticle(p).status, "position.x");
    p = ParticleDef{};
    p.velocity.y = kInf;
    requireRejected(w->createParticle(p).status, "velocity.y");
    p = ParticleDef{};
    p.material = 3;
    requireRejected(w->createParticle(p).status, "material");

    FillDef f;
    f.material = 9;
    requireRejected(w->fillBox(Aabb{{0, 0}, {1, 1}}, f).status, "material");
    requireRejected(w->fillBox(Aabb{{0, 0}, {kNaN, 1}}, FillDef{}).status, "box");
    requireRejected(w->fillBox(Aabb{{0, 0}, {0.001f, 0.001f}}, FillDef{}).status, "no lattice site");
    requireRejected(w->fillCircle(Vec2{0, 0}, -1.0f, FillDef{}).status, "radius");
    const Vec2 concave[] = {{0, 0}, {1, 0}, {0.2f, 0.2f}, {0, 1}};
    requireRejected(w->fillPolygon(concave, 4, FillDef{}).status, "convex");
    const Vec2 line[] = {{0, 0}, {1, 0}};
    requireRejected(w->fillPolygon(line, 2, FillDef{}).status, "3 vertices");

    NozzleDef n;
    n.velocity = Vec2{0, 0};
    requireRejected(w->createNozzle(n).status, "velocity");
    n = NozzleDef{};
    n.width = 0.0f;
    requireRejected(w->createNozzle(n).status, "width");
    requireRejected(w->destroyNozzle(4), "no such nozzle");

    requireRejected(w->step(0.0f), "dt");
    requireRejected(w->step(-1.0f), "dt");
    requireRejected(w->step(kNaN), "dt");
    requireRejected(w->setVelocity(1000, Vec2{}), "out of range");
    requireRejected(w->setVelocity(0, Vec2{kNaN, 0}), "finite");

    CHECK(w->particleCount() == filled);
    CHECK(w->time() == 0.0);
    CHECK(w->positions()[37].x == before.x);
    CHECK(w->positions()[37].y == before.y);
}
