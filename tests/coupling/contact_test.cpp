// Bodies reflect particles: every fixture type holds fluid, sensors are ignored, b2Filter decides,
// kinematic bodies push the fluid, and nothing tunnels (thin walls, fast bodies).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "coupling_scenes.h"

namespace {

const b2Vec2 kGravity(0.0f, -9.81f);
constexpr float kFrame = 1.0f / 60.0f;

// Fills a block of fluid above `y0` that falls onto whatever the test put below it.
void dropBlock(testing::CoupledScene& s, float x0, float x1, float y0, float y1) {
    REQUIRE(s.fluid().fillBox(fluid::Aabb{{x0, y0}, {x1, y1}}, fluid::FillDef{}));
}

int particlesBelow(const fluid::World& w, float y) {
    int n = 0;
    for (int i = 0; i < w.particleCount(); ++i) n += w.positions()[i].y < y;
    return n;
}

}  // namespace

TEST_CASE("every fixture type holds fluid and no particle ends inside", "[coupling][contact]") {
    for (int type = 0; type < 4; ++type) {
        testing::CoupledScene s = testing::makeCoupled(0.02f, kGravity);
        b2BodyDef bd;
        b2Body* ground = s.box2d->CreateBody(&bd);
        const char* name = "";
        if (type == 0) {
            name = "polygon";
            b2PolygonShape p;
            p.SetAsBox(3.0f, 0.1f, b2Vec2(0.0f, -0.1f), 0.0f);
            ground->CreateFixture(&p, 0.0f);
        } else if (type == 1) {
            name = "circle";
            b2CircleShape c;
            c.m_radius = 20.0f;  // a gentle dome: the fluid spreads over it and stays on top
            c.m_p.Set(0.0f, -20.0f);
            ground->CreateFixture(&c, 0.0f);
        } else if (type == 2) {
            name = "edge";
            b2EdgeShape e;
            e.SetTwoSided(b2Vec2(-3.0f, 0.0f), b2Vec2(3.0f, 0.0f));
            ground->CreateFixture(&e, 0.0f);
        } else {
            name = "chain";
            std::vector<b2Vec2> v;
            for (int k = 0; k <= 60; ++k) v.emplace_back(-3.0f + 0.1f * k, 0.02f * std::sin(3.0f * k));
            b2ChainShape chain;
            chain.CreateChain(v.data(), static_cast<int>(v.size()), b2Vec2(-3.1f, 0.0f), b2Vec2(3.1f, 0.0f));
            ground->CreateFixture(&chain, 0.0f);
        }
        dropBlock(s, -0.3f, 0.3f, 0.15f, 0.45f);
        const int n = s.fluid().particleCount();
        for (int k = 0; k < 40; ++k) {
            REQUIRE(s.coupled->step(kFrame));
            REQUIRE(s.coupled->countParticlesInside(0.1f * 0.02f) == 0);
        }
        INFO(name);
        // The block spread over the body but nothing fell through its top surface (the dome drops
        // 2.5 cm over the fluid's spread of 1 m, the chain's bumps 2 cm).
        CHECK(particlesBelow(s.fluid(), type == 1 ? -0.03f : -0.025f) == 0);
        CHECK(s.fluid().particleCount() == n);
    }
}

TEST_CASE("sensors are ignored, b2Filter decides which fixtures a material collides with", "[coupling][contact]") {
    for (int variant = 0; variant < 2; ++variant) {
        fluid::MaterialDef water;
        water.categoryBits = 0x0002;
        water.maskBits = 0xFFFF & ~0x0004;  // does not collide with category 4
        testing::CoupledScene s = testing::makeCoupled(0.02f, kGravity, fluid::ContainerDef{}, water);
        b2BodyDef bd;
        b2Body* ground = s.box2d->CreateBody(&bd);
        b2PolygonShape floorShape;
        floorShape.SetAsBox(1.0f, 0.1f, b2Vec2(0.0f, -0.6f), 0.0f);
        ground->CreateFixture(&floorShape, 0.0f);
        b2PolygonShape plate;
        plate.SetAsBox(0.5f, 0.05f);
        b2FixtureDef fd;
        fd.shape = &plate;
        if (variant == 0) fd.isSensor = true;
        else fd.filter.categoryBits = 0x0004;
        ground->CreateFixture(&fd);
        dropBlock(s, -0.2f, 0.2f, 0.1f, 0.3f);
        for (int k = 0; k < 45; ++k) REQUIRE(s.coupled->step(kFrame));
        INFO((variant == 0 ? "sensor" : "filtered"));
        // The fluid fell through the plate (y = 0) onto the floor below (y = -0.5).
        CHECK(particlesBelow(s.fluid(), -0.1f) == s.fluid().particleCount());
    }
}

TEST_CASE("a moving kinematic body pushes the fluid", "[coupling][contact]") {
    testing::CoupledScene s = testing::makeCoupled(0.02f, kGravity);
    testing::addTank(*s.box2d, 2.0f, 1.0f);
    REQUIRE(s.fluid().fillBox(fluid::Aabb{{0.0f, 0.0f}, {2.0f, 0.4f}}, fluid::FillDef{}));
    for (int k = 0; k < 30; ++k) REQUIRE(s.coupled->step(kFrame));
    b2Body* paddle = testing::addBox(*s.box2d, b2Vec2(0.4f, 0.3f), 0.03f, 0.25f, 0.0f, b2_kinematicBody);
    paddle->SetLinearVelocity(b2Vec2(1.0f, 0.0f));
    double momentumX = 0.0;
    for (int k = 0; k < 20; ++k) {
        REQUIRE(s.coupled->step(kFrame));
        REQUIRE(s.coupled->countParticlesInside(0.002f) == 0);
    }
    for (int i = 0; i < s.fluid().particleCount(); ++i) momentumX += s.fluid().velocities()[i].x;
    const double meanVx = momentumX / s.fluid().particleCount();
    INFO("mean fluid vx " << meanVx << " m/s");
    CHECK(meanVx > 0.02);
}

TEST_CASE("a thin wall holds fast fluid without leaking", "[coupling][tunneling]") {
    testing::CoupledScene s = testing::makeCoupled(0.02f, b2Vec2(0.0f, 0.0f));
    s.box2d->SetGravity(b2Vec2(0.0f, 0.0f));
    b2BodyDef bd;
    b2Body* wall = s.box2d->CreateBody(&bd);
    b2PolygonShape thin;
    thin.SetAsBox(0.01f, 5.0f);  // 2 cm thick (one spacing), 10 m tall
    wall->CreateFixture(&thin, 0.0f);
    fluid::FillDef fast;
    fast.velocity = fluid::Vec2{25.0f, 0.0f};  // 25 m/s at the wall: 0.4 m per 1/60 s frame
    REQUIRE(s.fluid().fillBox(fluid::Aabb{{-0.6f, -0.3f}, {-0.1f, 0.3f}}, fast));
    for (int k = 0; k < 12; ++k) {
        REQUIRE(s.coupled->step(kFrame));
        // Nothing reached the wall's middle or its far side, except around its ends (the splash
        // runs along the wall at about the impact speed).
        for (int i = 0; i < s.fluid().particleCount(); ++i) {
            const fluid::Vec2 p = s.fluid().positions()[i];
            if (std::fabs(p.y) < 4.9f) REQUIRE(p.x < 0.0f);
        }
        REQUIRE(s.coupled->countParticlesInside(0.0f) == 0);
    }
}

TEST_CASE("a body at 30 m/s through a pool leaves no particle behind the wall it hits", "[coupling][tunneling]") {
    testing::CoupledScene s = testing::makeCoupled(0.02f, kGravity);
    testing::addTank(*s.box2d, 3.0f, 8.0f, 0.02f);  // 2 cm thin tank walls, tall enough to hold the splash
    REQUIRE(s.fluid().fillBox(fluid::Aabb{{0.0f, 0.0f}, {3.0f, 0.4f}}, fluid::FillDef{}));
    for (int k = 0; k < 20; ++k) REQUIRE(s.coupled->step(kFrame));
    b2Body* bullet = testing::addBox(*s.box2d, b2Vec2(0.5f, 0.2f), 0.1f, 0.08f, 3000.0f);
    bullet->SetBullet(true);
    bullet->SetLinearVelocity(b2Vec2(30.0f, 0.0f));
    for (int k = 0; k < 40; ++k) {
        REQUIRE(s.coupled->step(kFrame));
        for (int i = 0; i < s.fluid().particleCount(); ++i) {
            const fluid::Vec2 p = s.fluid().positions()[i];
            if (p.y > 8.0f) continue;  // thrown over the walls
            REQUIRE(p.x > -0.005f);
            REQUIRE(p.x < 3.005f);
            REQUIRE(p.y > -0.005f);
        }
        REQUIRE(s.coupled->countParticlesInside(0.002f) == 0);
    }
}

TEST_CASE("a heavy crate dropped into a pool: no particle inside it after any step", "[coupling][stress]") {
    testing::CoupledScene s = testing::makeCoupled(0.02f, kGravity);
    testing::addTank(*s.box2d, 2.0f, 2.0f);
    REQUIRE(s.fluid().fillBox(fluid::Aabb{{0.0f, 0.0f}, {2.0f, 0.6f}}, fluid::FillDef{}));
    b2Body* crate = testing::addBox(*s.box2d, b2Vec2(1.0f, 1.4f), 0.25f, 0.12f, 1000.0f * 1000.0f);
    for (int k = 0; k < 90; ++k) {
        REQUIRE(s.coupled->step(kFrame));
        REQUIRE(s.coupled->countParticlesInside(0.002f) == 0);
    }
    // The dense crate went to the floor.
    CHECK(crate->GetPosition().y < 0.12f + 0.06f);
    CHECK(s.coupled->stats().energyLimited >= 0);
}

TEST_CASE("fluid spawned over a body: deep particles go, the rest settle without exploding", "[coupling][stress]") {
    testing::CoupledScene s = testing::makeCoupled(0.02f, kGravity);
    testing::addTank(*s.box2d, 4.0f, 4.0f);
    testing::addBox(*s.box2d, b2Vec2(2.0f, 1.0f), 0.5f, 0.3f, 0.0f, b2_staticBody);
    REQUIRE(s.fluid().fillBox(fluid::Aabb{{1.0f, 0.2f}, {3.0f, 2.2f}}, fluid::FillDef{}));  // 100 x 100
    const int spawned = s.fluid().particleCount();
    REQUIRE(s.coupled->countParticlesInside(0.0f) > 500);
    float fastest = 0.0f;  // over the first 0.1 s: before anything has fallen far
    int destroyed = 0;
    for (int k = 0; k < 60; ++k) {
        REQUIRE(s.coupled->step(kFrame));
        destroyed += s.coupled->stats().destroyedInside;
        REQUIRE(s.coupled->countParticlesInside(0.002f) == 0);
        if (k < 6)
            for (int i = 0; i < s.fluid().particleCount(); ++i)
                fastest = std::max(fastest, fluid::length(s.fluid().velocities()[i]));
    }
    INFO("destroyed " << destroyed << " of " << spawned << ", fastest particle in the first 0.1 s " << fastest
                      << " m/s");
    CHECK(destroyed > 0);
    CHECK(s.fluid().particleCount() == spawned - destroyed);
    // In 0.1 s gravity gives 1 m/s. The shallow overlap, pushed out to the surface, still kicks some
    // particles (13 m/s measured), but piling every buried particle onto the surface sent them to
    // the 72 m/s speed cap.
    CHECK(fastest < 20.0f);
}

TEST_CASE("the fluid wets a polygon's own outline, not Box2D's 1 cm skin around it", "[coupling][contact]") {
    // Box2D keeps polygons b2_polygonRadius apart; counted as part of the body, the skin made a
    // 0.4 m x 0.16 m crate displace a shape 2 cm wider and taller and float 1 cm high.
    const float s = 0.02f;
    testing::CoupledScene scene = testing::makeCoupled(s, b2Vec2(0.0f, -9.81f));
    testing::addTank(*scene.box2d, 1.0f, 1.0f);
    REQUIRE(scene.fluid().fillBox(fluid::Aabb{{0.0f, 0.0f}, {1.0f, 0.3f}}, fluid::FillDef{}));
    // A static slab held in the water: its bottom face at 0.15 m, with water below it and beside it.
    testing::addBox(*scene.box2d, b2Vec2(0.5f, 0.25f), 0.2f, 0.1f, 0.0f, b2_staticBody);
    for (int k = 0; k < 120; ++k) REQUIRE(scene.coupled->step(1.0f / 60.0f));
    // The closest particle centres under the slab's middle: half a spacing from its face (a fluid
    // particle's radius), not half a spacing plus the skin.
    float gap = 1.0f;
    const fluid::World& w = scene.fluid();
    for (int i = 0; i < w.particleCount(); ++i) {
        const fluid::Vec2 p = w.positions()[i];
        if (std::fabs(p.x - 0.5f) < 0.1f && p.y < 0.15f) gap = std::min(gap, 0.15f - p.y);
    }
    INFO("closest particle centre under the slab: " << gap << " m from its face (spacing " << s << " m, skin "
                                                    << b2_polygonRadius << " m)");
    CHECK(gap < 0.5f * s + 0.25f * b2_polygonRadius);
    CHECK(gap > 0.25f * s);
}
