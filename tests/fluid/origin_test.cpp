// A fluid-only scene 10 km from the global origin behaves exactly like the same scene at the origin
// when its world origin sits there; shiftOrigin re-expresses the state without changing the physics.
#include <catch2/catch.hpp>

#include <cmath>

#include "test_scenes.h"

using namespace fluid;

namespace {

// A small dam break built from global coordinates around `where`.
std::unique_ptr<World> damBreakAt(Vec2d where, Vec2d origin) {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.origin = origin;
    auto probe = World::create(def).value;  // only to convert global corners to local ones
    const Vec2 lo = probe->toLocal(where);
    const Vec2 hi = probe->toLocal(Vec2d{where.x + 1.0, where.y + 1.0});
    def.container.enabled = true;
    def.container.box = Aabb{lo, hi};
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{lo, probe->toLocal(Vec2d{where.x + 0.3, where.y + 0.5})}, FillDef{}));
    return w;
}

}  // namespace

TEST_CASE("a scene 10 km away with its origin there matches the scene at zero exactly", "[fluid][origin]") {
    auto home = damBreakAt(Vec2d{0.0, 0.0}, Vec2d{0.0, 0.0});
    auto far = damBreakAt(Vec2d{10000.0, -10000.0}, Vec2d{10000.0, -10000.0});
    for (int k = 0; k < 30; ++k) {
        REQUIRE(home->step(1.0f / 60.0f));
        REQUIRE(far->step(1.0f / 60.0f));
    }
    REQUIRE(home->particleCount() == far->particleCount());
    for (int i = 0; i < home->particleCount(); ++i) {
        REQUIRE(home->positions()[i].x == far->positions()[i].x);
        REQUIRE(home->positions()[i].y == far->positions()[i].y);
    }
    const Vec2d g = far->toGlobal(far->positions()[0]);
    CHECK(std::fabs(g.x - (10000.0 + home->positions()[0].x)) < 1e-9);
}

TEST_CASE("shiftOrigin moves the local frame without disturbing the flow", "[fluid][origin]") {
    auto a = damBreakAt(Vec2d{0.0, 0.0}, Vec2d{0.0, 0.0});
    auto b = damBreakAt(Vec2d{0.0, 0.0}, Vec2d{0.0, 0.0});
    for (int k = 0; k < 10; ++k) {
        REQUIRE(a->step(1.0f / 60.0f));
        REQUIRE(b->step(1.0f / 60.0f));
    }
    b->shiftOrigin(Vec2{0.5f, 0.25f});
    CHECK(b->origin().x == 0.5);
    CHECK(b->def().container.box.lower.x == -0.5f);
    // One more step: the same global positions up to the float rounding of the shifted coordinates
    // (over many steps the flow's own sensitivity amplifies rounding, as in any chaotic flow).
    REQUIRE(a->step(1.0f / 60.0f));
    REQUIRE(b->step(1.0f / 60.0f));
    double worst = 0.0;
    for (int i = 0; i < a->particleCount(); ++i) {
        const Vec2d pa = a->toGlobal(a->positions()[i]);
        const Vec2d pb = b->toGlobal(b->positions()[b->indexOf(a->idAt(i))]);
        worst = std::max(worst, std::hypot(pa.x - pb.x, pa.y - pb.y));
    }
    INFO("largest difference " << worst << " m");
    CHECK(worst < 1e-3 * a->spacing());
}
