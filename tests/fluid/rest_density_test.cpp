// Rest-density calibration: a rest lattice's interior particle has the lattice kernel sum; the
// target rho0 is that sum shifted by the near-pressure offset; and a fluid at rest in zero gravity
// settles at the lattice density (the offset cancels near-pressure's expansion).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "material_table.h"
#include "test_scenes.h"

using namespace fluid;

TEST_CASE("an interior particle of a rest lattice has the lattice kernel density", "[fluid][density]") {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.gravity = Vec2{0.0f, 0.0f};
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.4f, 0.4f}}, FillDef{}).value == testing::boxFillCount(0.4, 0.4, 0.02));
    std::vector<float> rho;
    w->computeDensities(rho);
    const LatticeSums sums = computeLatticeSums(kDefaultRadiusFactor);
    // The particle nearest the centre is far more than h from the edges.
    int centre = 0;
    for (int i = 0; i < w->particleCount(); ++i) {
        const Vec2 p = w->positions()[i];
        const Vec2 c = w->positions()[centre];
        if (std::hypot(p.x - 0.2f, p.y - 0.2f) < std::hypot(c.x - 0.2f, c.y - 0.2f)) centre = i;
    }
    CHECK(rho[static_cast<std::size_t>(centre)] == Approx(sums.density).epsilon(1e-4));
    // The triangular lattice of one site per s^2 has nearest-neighbour distance a = s sqrt(2 / sqrt(3));
    // within h = 2.5 s lie three shells of 6 neighbours, at a, sqrt(3) a and 2 a.
    const double a = std::sqrt(2.0 / std::sqrt(3.0)) / 2.5;  // in units of h
    double shells = 0.0;
    for (double r : {a, std::sqrt(3.0) * a, 2.0 * a}) shells += 6.0 * (1.0 - r) * (1.0 - r);
    CHECK(sums.density == Approx(shells).epsilon(1e-5));
}

TEST_CASE("Clavet's rho0 is the rest density plus the near-pressure offset", "[fluid][density]") {
    WorldDef def;
    def.particleSpacing = 0.02f;
    auto w = testing::makeWorld(def);
    const LatticeSums s = computeLatticeSums(kDefaultRadiusFactor);
    const float nr = MaterialDef{}.nearStiffnessRatio;
    const float offset = nr * s.nearDensity * s.nearPressureMoment / s.pressureMoment;
    CHECK(w->restDensity(0) == Approx(s.density).epsilon(1e-6));
    CHECK(w->pressureRestDensity(0) == Approx(s.density + offset).epsilon(1e-6));
    // A user-given rest density is kept as given, and gets the same offset.
    MaterialDef custom;
    custom.restDensity = 3.0f;
    REQUIRE(w->createMaterial(custom).value == 1);
    CHECK(w->restDensity(1) == 3.0f);
    CHECK(w->pressureRestDensity(1) == Approx(3.0f + offset).epsilon(1e-6));
}

TEST_CASE("a zero-gravity blob settles at the lattice density", "[fluid][density]") {
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.gravity = Vec2{0.0f, 0.0f};
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillCircle(Vec2{0.0f, 0.0f}, 0.4f, FillDef{}));
    for (int k = 0; k < 240; ++k) REQUIRE(w->step(1.0f / 60.0f));
    std::vector<float> rho;
    w->computeDensities(rho);
    const float lattice = computeLatticeSums(kDefaultRadiusFactor).density;
    // Interior: well inside the blob (its radius shrinks or grows by at most a few percent).
    double sum = 0.0;
    int count = 0;
    for (int i = 0; i < w->particleCount(); ++i) {
        const Vec2 p = w->positions()[i];
        if (std::hypot(p.x, p.y) < 0.4f - 3.0f * w->interactionRadius()) {
            sum += rho[static_cast<std::size_t>(i)];
            ++count;
        }
    }
    REQUIRE(count > 300);
    const double mean = sum / count;
    INFO("mean interior density " << mean << ", lattice " << lattice);
    // Without the offset the blob would expand until rho sat ~3.7% below the lattice value (nr = 0.2).
    CHECK(std::fabs(mean / lattice - 1.0) < 0.006);
}

TEST_CASE("cohesion: Clavet's negative pressure holds a spreading blob together, cohesion 0 does not",
          "[fluid][density]") {
    auto spreadAfterOneSecond = [](float cohesion) {
        WorldDef def;
        def.particleSpacing = 0.02f;
        def.gravity = Vec2{0.0f, 0.0f};
        MaterialDef m;
        m.cohesion = cohesion;
        auto w = testing::makeWorld(def, m);
        REQUIRE(w->fillCircle(Vec2{0.0f, 0.0f}, 0.2f, FillDef{}));
        for (int i = 0; i < w->particleCount(); ++i) {  // a gentle outward burst, 0.5 m/s at the rim
            const Vec2 p = w->positions()[i];
            REQUIRE(w->setVelocity(i, 2.5f * p));
        }
        for (int k = 0; k < 60; ++k) REQUIRE(w->step(1.0f / 60.0f));
        const Aabb b = w->bounds();
        return b.upper.x - b.lower.x;
    };
    const float cohesive = spreadAfterOneSecond(1.0f), loose = spreadAfterOneSecond(0.0f);
    INFO("width after 1 s: cohesion 1 " << cohesive << " m, cohesion 0 " << loose << " m");
    CHECK(cohesive < 0.9f * loose);
    MaterialDef bad;
    bad.cohesion = 1.5f;
    auto w = testing::makeWorld(WorldDef{});
    CHECK_FALSE(w->createMaterial(bad));
}
