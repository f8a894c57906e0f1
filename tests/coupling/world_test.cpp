// The coupled world's contract with the game's b2World: passes skipped without bodies, sleeping
// bodies stay asleep until fluid touches them, bodies may be destroyed between steps, ShiftOrigin
// moves both worlds.
#include <catch2/catch.hpp>

#include <cmath>

#include "coupling_scenes.h"

namespace {
const b2Vec2 kGravity(0.0f, -9.81f);
constexpr float kFrame = 1.0f / 60.0f;
}  // namespace

TEST_CASE("no body near the fluid: the solid passes do not run", "[coupling][profile]") {
    fluid::ContainerDef tank;
    tank.enabled = true;
    tank.box = fluid::Aabb{{0.0f, 0.0f}, {1.0f, 1.0f}};
    testing::CoupledScene s = testing::makeCoupled(0.02f, kGravity, tank);
    testing::addBox(*s.box2d, b2Vec2(10.0f, 10.0f), 0.2f, 0.2f, 0.0f, b2_staticBody);  // far away
    REQUIRE(s.fluid().fillBox(fluid::Aabb{{0.0f, 0.0f}, {0.5f, 0.5f}}, fluid::FillDef{}));
    REQUIRE(s.coupled->step(kFrame));
    CHECK(s.fluid().profile()[fluid::Pass::solids].runs == 0);
    testing::addBox(*s.box2d, b2Vec2(0.25f, 0.55f), 0.1f, 0.1f, 500.0f);  // resting on the water
    REQUIRE(s.coupled->step(kFrame));
    CHECK(s.fluid().profile()[fluid::Pass::solids].runs == s.fluid().profile().substeps);
}

TEST_CASE("gravity comes from the b2World", "[coupling]") {
    testing::CoupledScene s = testing::makeCoupled(0.02f, b2Vec2(0.0f, -9.81f));
    REQUIRE(s.fluid().fillBox(fluid::Aabb{{0.0f, 0.0f}, {0.2f, 0.2f}}, fluid::FillDef{}));
    s.box2d->SetGravity(b2Vec2(0.0f, 5.0f));  // the game flips gravity
    REQUIRE(s.coupled->step(kFrame));
    double vy = 0.0;
    for (int i = 0; i < s.fluid().particleCount(); ++i) vy += s.fluid().velocities()[i].y;
    CHECK(vy / s.fluid().particleCount() > 0.05);
}

TEST_CASE("a sleeping body stays asleep until fluid reaches it, then wakes", "[coupling]") {
    testing::CoupledScene s = testing::makeCoupled(0.02f, kGravity);
    testing::addTank(*s.box2d, 2.0f, 2.0f);
    b2Body* crate = testing::addBox(*s.box2d, b2Vec2(1.5f, 0.1f), 0.2f, 0.1f, 2000.0f);
    for (int k = 0; k < 120 && crate->IsAwake(); ++k) s.box2d->Step(kFrame, 8, 3);
    REQUIRE_FALSE(crate->IsAwake());
    REQUIRE(s.fluid().fillBox(fluid::Aabb{{0.0f, 0.0f}, {0.4f, 0.8f}}, fluid::FillDef{}));
    REQUIRE(s.coupled->step(kFrame));  // fluid far away: the crate sleeps on
    CHECK_FALSE(crate->IsAwake());
    bool woke = false;
    for (int k = 0; k < 90 && !woke; ++k) {
        REQUIRE(s.coupled->step(kFrame));
        woke = crate->IsAwake();
    }
    CHECK(woke);
}

TEST_CASE("bodies destroyed between steps leave no trace", "[coupling]") {
    testing::CoupledScene s = testing::makeCoupled(0.02f, kGravity);
    testing::addTank(*s.box2d, 1.0f, 2.0f);
    b2Body* shelf = testing::addBox(*s.box2d, b2Vec2(0.5f, 0.8f), 0.5f, 0.05f, 0.0f, b2_staticBody);
    REQUIRE(s.fluid().fillBox(fluid::Aabb{{0.1f, 0.9f}, {0.9f, 1.2f}}, fluid::FillDef{}));
    for (int k = 0; k < 30; ++k) REQUIRE(s.coupled->step(kFrame));
    int onShelf = 0;
    for (int i = 0; i < s.fluid().particleCount(); ++i) onShelf += s.fluid().positions()[i].y > 0.85f;
    REQUIRE(onShelf == s.fluid().particleCount());
    s.box2d->DestroyBody(shelf);
    // 0.4 s to fall, then time for the splash up the tank's walls to fall back.
    for (int k = 0; k < 90; ++k) REQUIRE(s.coupled->step(kFrame));
    int fallen = 0;
    for (int i = 0; i < s.fluid().particleCount(); ++i) fallen += s.fluid().positions()[i].y < 0.75f;
    CHECK(fallen == s.fluid().particleCount());
}

TEST_CASE("shiftOrigin shifts the b2World and the fluid together", "[coupling][origin]") {
    testing::CoupledScene s = testing::makeCoupled(0.02f, kGravity);
    b2Body* crate = testing::addBox(*s.box2d, b2Vec2(1.0f, 1.0f), 0.1f, 0.1f, 500.0f);
    REQUIRE(s.fluid().fillBox(fluid::Aabb{{0.0f, 0.0f}, {0.2f, 0.2f}}, fluid::FillDef{}));
    const fluid::Vec2 p0 = s.fluid().positions()[0];
    s.coupled->shiftOrigin(b2Vec2(0.5f, 0.25f));
    CHECK(crate->GetPosition().x == Approx(0.5f));
    CHECK(s.fluid().positions()[0].x == Approx(p0.x - 0.5f));
    CHECK(s.fluid().origin().x == Approx(0.5));
}
