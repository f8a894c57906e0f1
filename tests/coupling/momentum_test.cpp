// Particles push bodies with exactly the impulses bodies give particles: in zero gravity the total
// momentum of fluid plus free bodies is conserved while nothing touches the static walls, with
// Clavet's relaxation alone and with the coarse projection (whose pressure on bodies is solved with
// their motion).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "coupling_scenes.h"

namespace {

void checkMomentumOfFluidAndBodies(const fluid::SolverDef& solver) {
    testing::CoupledScene s = testing::makeCoupled(0.02f, b2Vec2(0.0f, 0.0f), {}, {}, solver);
    s.box2d->SetGravity(b2Vec2(0.0f, 0.0f));
    testing::addTank(*s.box2d, 6.0f, 6.0f);  // walls far from everything below
    // The bodies start clear of the fluid (a circle of radius 0.3 at (3, 3)) and run into it.
    b2Body* a = testing::addBox(*s.box2d, b2Vec2(2.2f, 3.0f), 0.15f, 0.1f, 800.0f);
    b2Body* b = testing::addBox(*s.box2d, b2Vec2(3.8f, 3.1f), 0.1f, 0.1f, 1500.0f);
    a->SetLinearVelocity(b2Vec2(1.5f, 0.2f));
    b->SetLinearVelocity(b2Vec2(-1.0f, -0.3f));
    b->SetAngularVelocity(2.0f);
    REQUIRE(s.fluid().fillCircle(fluid::Vec2{3.0f, 3.0f}, 0.3f, fluid::FillDef{}));
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-0.3f, 0.3f);
    for (int i = 0; i < s.fluid().particleCount(); ++i) REQUIRE(s.fluid().setVelocity(i, fluid::Vec2{u(rng), u(rng)}));

    auto total = [&](double& scale) {
        b2Vec2 p = a->GetMass() * a->GetLinearVelocity() + b->GetMass() * b->GetLinearVelocity();
        scale = a->GetMass() * a->GetLinearVelocity().Length() + b->GetMass() * b->GetLinearVelocity().Length();
        const float m = s.fluid().particleMass(0);
        for (int i = 0; i < s.fluid().particleCount(); ++i) {
            const fluid::Vec2 v = s.fluid().velocities()[i];
            p += m * b2Vec2(v.x, v.y);
            scale += m * std::hypot(v.x, v.y);
        }
        return p;
    };
    double scale0 = 0.0, scale1 = 0.0;
    const b2Vec2 p0 = total(scale0);
    int contacts = 0, limited = 0;
    for (int k = 0; k < 45; ++k) {
        REQUIRE(s.coupled->step(1.0f / 60.0f));
        contacts += s.coupled->stats().contacts;
        limited += s.coupled->stats().energyLimited;
        const fluid::Aabb box = s.fluid().bounds();
        // Nothing touches the static walls (x, y in [0, 6]); a particle touches at half a spacing.
        REQUIRE(box.lower.x > 0.02f);
        REQUIRE(box.upper.x < 5.98f);
        REQUIRE(box.lower.y > 0.02f);
        REQUIRE(box.upper.y < 5.98f);
    }
    const b2Vec2 p1 = total(scale1);
    INFO("momentum before (" << p0.x << ", " << p0.y << "), after (" << p1.x << ", " << p1.y << "), scale " << scale0
                             << ", contacts " << contacts << ", energy-limited impulses " << limited);
    REQUIRE(contacts > 100);  // the bodies did hit the fluid
    CHECK(std::fabs(p1.x - p0.x) < 2e-3 * scale0);
    CHECK(std::fabs(p1.y - p0.y) < 2e-3 * scale0);
}

}  // namespace

TEST_CASE("zero gravity: momentum of fluid and bodies together is conserved", "[coupling][momentum]") {
    checkMomentumOfFluidAndBodies(fluid::SolverDef{});
}

TEST_CASE("coarse projection: zero gravity, fluid and free bodies keep their momentum",
          "[coupling][projection][momentum]") {
    fluid::SolverDef solver;
    solver.coarseProjection = true;
    checkMomentumOfFluidAndBodies(solver);
}
