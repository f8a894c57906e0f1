// The viewer's mouse tools on real scenes: dragging a body with a b2MouseJoint, and pouring fluid.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>

#include <box2d/box2d.h>

#include "body_drag.h"
#include "fluid_pour.h"
#include "scenes/scene_registry.h"

namespace {

std::unique_ptr<scenes::Scene> makeScene(const char* name, int particles) {
    scenes::SceneOptions options;
    options.particles = particles;
    fluid::Result<std::unique_ptr<scenes::Scene>> created = scenes::createScene(name, options);
    REQUIRE(created.isOk());
    return std::move(created.value);
}

b2Body* firstDynamicBody(b2World& world) {
    for (b2Body* body = world.GetBodyList(); body; body = body->GetNext()) {
        if (body->GetType() == b2_dynamicBody) return body;
    }
    return nullptr;
}

// Smallest distance from particle `index` to any other particle [m].
float nearestOther(const fluid::World& world, int index) {
    float best = std::numeric_limits<float>::max();
    for (int j = 0; j < world.particleCount(); ++j) {
        if (j != index) best = std::min(best, fluid::length(world.positions()[j] - world.positions()[index]));
    }
    return best;
}

}  // namespace

TEST_CASE("dragging a crate pulls it to the cursor, and releasing leaves the world's bodies and joints as they were",
          "[viewer]") {
    std::unique_ptr<scenes::Scene> scene = makeScene("floating_crates", 2000);
    b2World& world = *scene->box2dWorld();
    b2Body* crate = firstDynamicBody(world);
    REQUIRE(crate != nullptr);
    const int bodies = world.GetBodyCount(), joints = world.GetJointCount();

    viewer::BodyDrag drag;
    const b2Vec2 start = crate->GetWorldCenter();
    REQUIRE(drag.begin(&world, start));
    CHECK(drag.active());
    CHECK(world.GetBodyCount() == bodies + 1);  // the ground body the joint hangs from
    CHECK(world.GetJointCount() == joints + 1);

    const b2Vec2 target = start + b2Vec2(0.0f, 0.5f);
    drag.moveTo(target);
    for (int frame = 0; frame < 60; ++frame) REQUIRE(scene->step().isOk());
    // A 5 Hz, 0.7-damped joint settles within a second: the crate hangs near the cursor.
    CHECK(crate->GetWorldCenter().y - start.y > 0.4f);
    CHECK(std::abs(crate->GetWorldCenter().y - target.y) < 0.1f);

    drag.end();
    CHECK_FALSE(drag.active());
    CHECK(world.GetBodyCount() == bodies);
    CHECK(world.GetJointCount() == joints);
}

TEST_CASE("a drag starts only on a dynamic body and never in a scene without a b2World", "[viewer]") {
    viewer::BodyDrag drag;
    CHECK_FALSE(drag.begin(nullptr, b2Vec2(0.1f, 0.1f)));  // dam_break and other fluid-only scenes

    std::unique_ptr<scenes::Scene> scene = makeScene("floating_crates", 2000);
    b2World& world = *scene->box2dWorld();
    const int bodies = world.GetBodyCount(), joints = world.GetJointCount();
    const fluid::Aabb& tank = scene->bounds().tank;
    // Just above the tank's floor, under the water: no dynamic body there (the static floor does not count).
    CHECK_FALSE(drag.begin(&world, b2Vec2(tank.lower.x + 0.05f, tank.lower.y - 0.01f)));
    CHECK_FALSE(drag.begin(&world, b2Vec2(tank.lower.x + 0.05f, tank.lower.y + 0.01f)));
    CHECK_FALSE(drag.active());
    CHECK(world.GetBodyCount() == bodies);
    CHECK(world.GetJointCount() == joints);
}

TEST_CASE("pouring fills the 3x3 pattern once, never closer than 0.9 spacing to a particle, only inside the tank",
          "[viewer]") {
    std::unique_ptr<scenes::Scene> scene = makeScene("dam_break", 2000);
    fluid::World& world = scene->world();
    const fluid::Aabb& tank = scene->bounds().tank;
    const float s = world.spacing();
    const int before = world.particleCount();

    // The dam_break column fills the left quarter; the right half of the tank is empty.
    const fluid::Vec2 empty{0.75f * tank.upper.x, 0.5f * tank.upper.y};
    CHECK(viewer::pourFluid(*scene, empty) == viewer::kPourSide * viewer::kPourSide);
    CHECK(world.particleCount() == before + viewer::kPourSide * viewer::kPourSide);
    for (int i = before; i < world.particleCount(); ++i) {
        CHECK(nearestOther(world, i) >= 0.9f * s);
        CHECK(world.materials()[i] == 0);
    }
    // Holding the button on the same spot stacks nothing.
    CHECK(viewer::pourFluid(*scene, empty) == 0);
    // Into the standing column (x up to a quarter of the tank, y up to half): every site is crowded.
    CHECK(viewer::pourFluid(*scene, {0.125f * tank.upper.x, 0.25f * tank.upper.y}) == 0);
    // Outside the tank: nothing.
    CHECK(viewer::pourFluid(*scene, {tank.upper.x + 1.0f, 0.5f * tank.upper.y}) == 0);

    // At the right wall (pattern columns at -1.6, -0.6 and +0.4 spacings from it): only the two columns
    // at least half a spacing inside the tank.
    const int atWall = world.particleCount();
    const int created = viewer::pourFluid(*scene, {tank.upper.x - 0.6f * s, 0.5f * tank.upper.y});
    CHECK(created == 2 * viewer::kPourSide);
    for (int i = atWall; i < world.particleCount(); ++i) {
        CHECK(world.positions()[i].x <= tank.upper.x - 0.5f * s);
    }
}

TEST_CASE("pouring skips sites inside or next to a Box2D body", "[viewer]") {
    std::unique_ptr<scenes::Scene> scene = makeScene("floating_crates", 2000);
    b2Body* crate = firstDynamicBody(*scene->box2dWorld());
    REQUIRE(crate != nullptr);
    const b2Vec2 c = crate->GetWorldCenter();
    const int before = scene->world().particleCount();
    // Crates are 0.4 m wide; the 3x3 pattern spans two spacings (a few cm) around the centre.
    CHECK(viewer::pourFluid(*scene, {c.x, c.y}) == 0);
    CHECK(scene->world().particleCount() == before);
}
