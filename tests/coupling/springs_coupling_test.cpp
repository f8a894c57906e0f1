// Springs with Box2D bodies: a plastic dough block keeps the dent a press leaves, an elastic block
// does not, and a crate rests on jelly without sinking into it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "coupling_scenes.h"

namespace {

constexpr float kFrame = 1.0f / 60.0f;

// Height of the block's top within 4 cm of x [m].
float topNear(const fluid::World& w, fluid::ObjectId id, float x) {
    float top = -1.0f;
    for (int i = 0; i < w.particleCount(); ++i)
        if (w.objects()[i] == id && std::fabs(w.positions()[i].x - x) < 0.04f) top = std::max(top, w.positions()[i].y);
    return top;
}

// Presses a kinematic box 6 cm into a block resting on the floor, holds it, lifts it, and returns the
// fraction of the pressed dent left 2 s after release.
double retainedDent(fluid::ObjectKind kind) {
    fluid::ContainerDef tank;
    tank.enabled = true;
    tank.box = fluid::Aabb{{0.0f, 0.0f}, {1.0f, 1.0f}};
    // A frictionless floor isolates the material: with floor friction the base of any block, spread
    // by the press, stays spread (measured: an elastic block kept 19% of the dent at friction 0.5,
    // 9% at 0.1, none at 0).
    tank.friction = 0.0f;
    testing::CoupledScene s = testing::makeCoupled(0.02f, b2Vec2(0.0f, -9.81f), tank);
    fluid::ObjectDef block;
    block.kind = kind;
    block.stiffness = 15.0f;
    block.yieldRatio = 0.05f;
    block.plasticity = 4.0f;
    const fluid::ObjectId id = s.fluid().createObjectBox(fluid::Aabb{{0.25f, 0.0f}, {0.75f, 0.2f}}, block).value;
    for (int k = 0; k < 60; ++k) REQUIRE(s.coupled->step(kFrame));  // settle
    const float top0 = topNear(s.fluid(), id, 0.5f);
    b2Body* press = testing::addBox(*s.box2d, b2Vec2(0.5f, top0 + 0.12f), 0.08f, 0.1f, 0.0f, b2_kinematicBody);
    float deepest = 0.0f;
    for (int k = 0; k < 240; ++k) {
        const float t = k * kFrame;
        const float bottom = press->GetPosition().y - 0.1f;
        float vy = 0.0f;
        if (t < 2.0f && bottom > top0 - 0.06f) vy = -0.2f;  // press down to 6 cm below the top
        if (t >= 2.5f) vy = 0.5f;                           // then lift off
        press->SetLinearVelocity(b2Vec2(0.0f, vy));
        REQUIRE(s.coupled->step(kFrame));
        REQUIRE(s.coupled->countParticlesInside(0.002f) == 0);
        if (t < 2.5f) deepest = std::max(deepest, top0 - topNear(s.fluid(), id, 0.5f));
    }
    for (int k = 0; k < 120; ++k) REQUIRE(s.coupled->step(kFrame));  // 2 s after release
    const float left = top0 - topNear(s.fluid(), id, 0.5f);
    INFO("pressed " << deepest << " m, left " << left << " m");
    REQUIRE(deepest > 0.04f);
    return left / deepest;
}

}  // namespace

TEST_CASE("a pressed dough block keeps its dent, an elastic block springs back", "[coupling][springs]") {
    const double dough = retainedDent(fluid::ObjectKind::plastic);
    const double jelly = retainedDent(fluid::ObjectKind::elastic);
    INFO("dent retained: dough " << dough << ", elastic " << jelly);
    CHECK(dough >= 0.5);
    CHECK(jelly < 0.1);  // negative: it sprang back above its settled top
}

TEST_CASE("a crate rests on a jelly block without sinking into it", "[coupling][springs]") {
    testing::CoupledScene s = testing::makeCoupled(0.02f, b2Vec2(0.0f, -9.81f));
    testing::addTank(*s.box2d, 1.0f, 1.0f);
    fluid::ObjectDef jelly;
    jelly.stiffness = 25.0f;
    const fluid::ObjectId id = s.fluid().createObjectBox(fluid::Aabb{{0.3f, 0.0f}, {0.7f, 0.2f}}, jelly).value;
    b2Body* crate = testing::addBox(*s.box2d, b2Vec2(0.5f, 0.3f), 0.1f, 0.05f, 500.0f);
    for (int k = 0; k < 180; ++k) {
        REQUIRE(s.coupled->step(kFrame));
        REQUIRE(s.coupled->countParticlesInside(0.002f) == 0);
    }
    const float top = topNear(s.fluid(), id, 0.5f);
    const float crateBottom = crate->GetPosition().y - 0.05f;
    INFO("jelly top " << top << " m, crate bottom " << crateBottom << " m");
    CHECK(crateBottom > top);                         // on top of it, not inside
    CHECK(crateBottom - top < 0.05f);                 // resting on it, not floating above
    CHECK(std::fabs(crate->GetLinearVelocity().y) < 0.05f);
}

TEST_CASE("two bodies pulling a tearable jelly apart break its springs and the pieces separate",
          "[coupling][springs]") {
    testing::CoupledScene s = testing::makeCoupled(0.02f, b2Vec2(0.0f, 0.0f));
    s.box2d->SetGravity(b2Vec2(0.0f, 0.0f));
    fluid::ObjectDef jelly;
    jelly.stiffness = 10.0f;
    jelly.breakRatio = 1.3f;
    const fluid::ObjectId id = s.fluid().createObjectBox(fluid::Aabb{{0.0f, 0.0f}, {0.8f, 0.1f}}, jelly).value;
    const int springs0 = s.fluid().objectInfo(id).value.springCount;
    // Two kinematic grips through the bar near its ends (the particles they overlap are moved out on
    // the first step), pulled outwards at 1 m/s.
    b2Body* left = testing::addBox(*s.box2d, b2Vec2(0.1f, 0.05f), 0.02f, 0.1f, 0.0f, b2_kinematicBody);
    b2Body* right = testing::addBox(*s.box2d, b2Vec2(0.7f, 0.05f), 0.02f, 0.1f, 0.0f, b2_kinematicBody);
    left->SetLinearVelocity(b2Vec2(-1.0f, 0.0f));
    right->SetLinearVelocity(b2Vec2(1.0f, 0.0f));
    for (int k = 0; k < 30; ++k) REQUIRE(s.coupled->step(kFrame));
    const int springs1 = s.fluid().objectInfo(id).value.springCount;
    std::vector<float> xs;
    for (int i = 0; i < s.fluid().particleCount(); ++i) xs.push_back(s.fluid().positions()[i].x);
    std::sort(xs.begin(), xs.end());
    float gap = 0.0f;
    for (std::size_t k = 1; k < xs.size(); ++k) gap = std::max(gap, xs[k] - xs[k - 1]);
    INFO("springs " << springs0 << " -> " << springs1 << ", widest gap " << gap << " m");
    CHECK(springs1 < springs0);
    CHECK(gap > s.fluid().interactionRadius());
}
