// Pair displacements and impulses are symmetric: in zero gravity the fluid's total momentum stays
// constant while no particle touches a wall, with two materials of different mass and viscosity on.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "test_scenes.h"

using namespace fluid;

TEST_CASE("zero gravity: total momentum is conserved while no particle touches a wall", "[fluid][momentum]") {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.gravity = Vec2{0.0f, 0.0f};
    def.container.enabled = true;
    def.container.box = Aabb{{-2.0f, -2.0f}, {2.0f, 2.0f}};
    MaterialDef water;
    water.viscositySigma = 0.5f;
    water.viscosityBeta = 0.2f;
    auto w = testing::makeWorld(def, water);
    MaterialDef heavy = water;
    heavy.density = 3000.0f;  // different mass: the split must still conserve momentum
    heavy.viscosityBeta = 1.0f;
    REQUIRE(testing::fillTwoMassBlobs(*w, w->createMaterial(heavy).value, 7));

    const Vec2d p0 = testing::momentum(*w);
    const double scale = testing::momentumScale(*w);
    const double energy0 = testing::kineticEnergy(*w);
    // A particle touches a wall once it is within half a spacing of it; none may get that close.
    const float inner = 2.0f - w->spacing();
    for (int k = 0; k < 60; ++k) {
        REQUIRE(w->step(1.0f / 60.0f));
        const Aabb b = w->bounds();
        REQUIRE(b.lower.x > -inner);
        REQUIRE(b.upper.x < inner);
        REQUIRE(b.lower.y > -inner);
        REQUIRE(b.upper.y < inner);
    }
    const Vec2d p1 = testing::momentum(*w);
    INFO("momentum before (" << p0.x << ", " << p0.y << ") after (" << p1.x << ", " << p1.y << "), scale " << scale);
    // Tolerance: positions are floats, so every substep rounds each particle by up to an ulp (6e-8 m
    // here), which its velocity (x - xPrev) / dt carries on; over these ~600 substeps that random walk
    // reaches about 1e-4 of sum |m v| (measured: 2.3e-5 in Release, 6.7e-5 in Debug, 1.6e-4 under ASan+UBSan,
    // whose code rounds differently). An unpaired impulse would show as 1e-2 or more.
    CHECK(std::fabs(p1.x - p0.x) < 5e-4 * scale);
    CHECK(std::fabs(p1.y - p0.y) < 5e-4 * scale);
    // The fluid did interact: kinetic energy fell (viscosity and the scheme's damping).
    CHECK(testing::kineticEnergy(*w) < energy0);
}
