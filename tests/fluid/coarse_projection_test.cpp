// Coarse-grid projection (SolverDef::coarseProjection): a pool over 100 particles deep carries its
// weight at its rest density with few substeps (where Clavet's relaxation alone is compressed several
// times as much), its energy never grows, a weightless blob keeps its momentum, and the displacement
// never pushes a particle out of the container.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "test_scenes.h"

using namespace fluid;

namespace {

constexpr float kFrame = 1.0f / 60.0f;
constexpr float kWidth = 0.6f, kDepth = 1.0f;

// A column kWidth x kDepth at 9 mm spacing: 115 rows (over 100 particles deep), 72 particles wide.
std::unique_ptr<World> deepPool(bool projection, int substeps) {
    WorldDef def;
    def.particleSpacing = 0.009f;
    def.container.enabled = true;
    def.container.box = Aabb{{0.0f, 0.0f}, {kWidth, 1.5f * kDepth}};
    def.solver.coarseProjection = projection;
    def.solver.substeps = substeps;
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {kWidth, kDepth}}, FillDef{}));
    return w;
}

// Mean |rho / rho_rest - 1| over the particles more than two interaction radii from the walls and
// three below the surface (the interior, as the scenes measure it).
double interiorDensityError(const World& w) {
    std::vector<float> rho;
    w.computeDensities(rho);
    const float h = w.interactionRadius(), rest = w.restDensity(0);
    float top = 0.0f;
    for (int i = 0; i < w.particleCount(); ++i) top = std::max(top, w.positions()[i].y);
    double sum = 0.0;
    int n = 0;
    for (int i = 0; i < w.particleCount(); ++i) {
        const Vec2 x = w.positions()[i];
        if (x.x < 2 * h || x.x > kWidth - 2 * h || x.y < 2 * h || x.y > top - 3 * h) continue;
        sum += std::fabs(rho[i] / rest - 1.0f);
        ++n;
    }
    REQUIRE(n > 1000);
    return sum / n;
}

double potentialEnergy(const World& w) {
    double e = 0.0;
    for (int i = 0; i < w.particleCount(); ++i)
        e += w.particleMass(w.materials()[i]) * 9.81 * w.positions()[i].y;
    return e;
}

}  // namespace

TEST_CASE("projection: a pool over 100 particles deep rests within 1% of its density at 4 substeps",
          "[fluid][projection]") {
    // Measured: 0.5-0.6% with the projection; Clavet alone at the same 4 substeps (its stiffness
    // capped by stability) about 10x that.
    double withProjection = 0.0, without = 0.0;
    for (bool projection : {true, false}) {
        auto w = deepPool(projection, 4);
        for (int k = 0; k < 180; ++k) REQUIRE(w->step(kFrame));  // 3 s to settle
        double sum = 0.0;
        for (int k = 0; k < 60; ++k) {  // mean over the next second
            REQUIRE(w->step(kFrame));
            if (k % 10 == 9) sum += interiorDensityError(*w);
        }
        (projection ? withProjection : without) = sum / 6.0;
    }
    INFO("mean interior density error: " << withProjection << " with the projection, " << without << " without");
    CHECK(withProjection <= 0.01);
    CHECK(without >= 3.0 * withProjection);
}

TEST_CASE("projection: a settling pool never gains energy, and stays in its container", "[fluid][projection]") {
    auto w = deepPool(true, 4);
    const double lattice = testing::kineticEnergy(*w) + potentialEnergy(*w);
    const double scale = potentialEnergy(*w);  // [J], for the tolerance
    // The first frame is the fill's: a lattice at rest density is not in balance with gravity and its
    // free surface, and what it releases shows as kinetic energy in the top 10 cm (measured 0.58 J,
    // 2e-4 of the pool's potential energy; `fluid-bench stress` counts the first frame as the spawn's
    // work for the same reason). From then on the total may never grow.
    REQUIRE(w->step(kFrame));
    double peakKinetic = testing::kineticEnergy(*w);
    const double start = peakKinetic + potentialEnergy(*w);
    INFO("after the first frame: " << start << " J against " << lattice << " J at rest on the lattice");
    REQUIRE(start <= lattice + 5e-4 * scale);
    for (int k = 1; k < 240; ++k) {
        REQUIRE(w->step(kFrame));
        const double kinetic = testing::kineticEnergy(*w);
        peakKinetic = std::max(peakKinetic, kinetic);
        const double total = kinetic + potentialEnergy(*w);
        INFO("frame " << k << ": energy " << total << " J against " << start << " J after the first frame");
        REQUIRE(total <= start + 1e-4 * scale);
        const Aabb b = w->bounds();
        REQUIRE(b.lower.x >= 0.0f);
        REQUIRE(b.upper.x <= kWidth);
        REQUIRE(b.lower.y >= 0.0f);
    }
    // Settled: the last frame's kinetic energy is a small share of the settling peak.
    CHECK(testing::kineticEnergy(*w) <= 0.2 * peakKinetic);
}

TEST_CASE("projection: a compressed weightless blob keeps its momentum", "[fluid][projection][momentum]") {
    // The blob sits on a square lattice of 0.9 rest spacings (23% over its rest density, and off its
    // rest packing), so the projection has compression to remove in every cell; no walls take momentum.
    WorldDef def = testing::weightlessDef();
    def.solver.coarseProjection = true;
    def.solver.substeps = 4;
    auto w = testing::makeWorld(def);
    const float step = 0.9f * def.particleSpacing;
    for (int j = 0; j < 30; ++j)
        for (int i = 0; i < 50; ++i) {
            ParticleDef particle;
            particle.position = Vec2{i * step, j * step};
            particle.velocity = Vec2{0.3f, -0.1f};
            REQUIRE(w->createParticle(particle));
        }
    const Vec2d p0 = testing::momentum(*w);
    double massSum = 0.0;
    for (int i = 0; i < w->particleCount(); ++i) massSum += w->particleMass(w->materials()[i]);
    const double speedScale = 0.3;  // [m/s]
    double drift = 0.0;
    for (int k = 0; k < 60; ++k) {
        REQUIRE(w->step(kFrame));
        const Vec2d p = testing::momentum(*w);
        drift = std::max(drift, std::hypot(p.x - p0.x, p.y - p0.y));
    }
    INFO("largest momentum drift " << drift << " kg m/s, against M v = " << massSum * speedScale);
    CHECK(drift <= 0.01 * massSum * speedScale);
}

TEST_CASE("projection: fluid inside a container it does not touch keeps its momentum, two masses",
          "[fluid][projection][momentum]") {
    // A closed grid: the container's walls could take momentum, but no fluid lies in an edge cell, so
    // the projection's mass-weighted mean move is removed as in open space. (Before, it was not: the
    // momentum drifted by 9% of sum |m v| in one second.)
    WorldDef def = testing::weightlessDef();
    def.solver.coarseProjection = true;
    def.container.enabled = true;
    def.container.box = Aabb{{-2.0f, -2.0f}, {2.0f, 2.0f}};
    auto w = testing::makeWorld(def);
    MaterialDef heavy;
    heavy.density = 3000.0f;
    REQUIRE(testing::fillTwoMassBlobs(*w, w->createMaterial(heavy).value, 7));
    const Vec2d p0 = testing::momentum(*w);
    const double scale = testing::momentumScale(*w);
    for (int k = 0; k < 60; ++k) {
        REQUIRE(w->step(kFrame));
        const Aabb b = w->bounds();
        REQUIRE(b.lower.x > -1.8f);  // clear of the walls' cells (2 h = 0.1 m)
        REQUIRE(b.upper.x < 1.8f);
        REQUIRE(b.lower.y > -1.8f);
        REQUIRE(b.upper.y < 1.8f);
    }
    const Vec2d p1 = testing::momentum(*w);
    INFO("momentum before (" << p0.x << ", " << p0.y << ") after (" << p1.x << ", " << p1.y << "), scale " << scale);
    CHECK(std::fabs(p1.x - p0.x) < 2e-3 * scale);
    CHECK(std::fabs(p1.y - p0.y) < 2e-3 * scale);
}

TEST_CASE("projection: a particle flung far away makes it skip that substep instead of allocating a huge grid",
          "[fluid][projection][validation]") {
    WorldDef def = testing::weightlessDef();
    def.solver.coarseProjection = true;
    def.solver.substeps = 2;
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.3f, 0.3f}}, FillDef{}));
    ParticleDef far;
    far.position = Vec2{5.0e5f, -3.0e5f};  // a grid of 5 cm cells over this would hold 1e14 cells
    REQUIRE(w->createParticle(far));
    const int n = w->particleCount();
    for (int k = 0; k < 5; ++k) REQUIRE(w->step(kFrame));
    CHECK(w->particleCount() == n);
    CHECK(w->profile()[Pass::projection].runs == 2);
    for (int i = 0; i < n; ++i) REQUIRE(std::isfinite(w->positions()[i].x));
}

TEST_CASE("projection: a collider's non-finite or empty solid pieces are ignored, the fluid stays finite",
          "[fluid][projection]") {
    // A game's own SolidHooks may hand over garbage; the projection must not take a NaN area or
    // outline into its solve.
    struct BadCollider final : SolidHooks {
        int body = -1;
        bool hasSolidsNear(const Aabb&) override { return true; }
        float fastestSolidSpeed() override { return 0.0f; }
        void sampleBoundaries(SubstepAccess& access) override {
            const float nan = std::numeric_limits<float>::quiet_NaN();
            const float inf = std::numeric_limits<float>::infinity();
            access.addSolidArea(Vec2{0.5f, 0.2f}, nan, -1);
            access.addSolidArea(Vec2{nan, 0.2f}, 0.01f, -1);
            access.addSolidArea(Vec2{0.5f, 0.2f}, inf, -1);
            access.addSolidArea(Vec2{0.5f, 0.2f}, -1.0f, 7);  // negative area, unknown body
            body = access.addMovableBody(Vec2{0.5f, 0.2f}, nan, 1.0f);
            CHECK(body == -1);
            // A non-finite motion would enter the solve as swept area.
            CHECK(access.addMovableBody(Vec2{0.5f, 0.2f}, 1.0f, 1.0f, Vec2{nan, 0.0f}) == -1);
            CHECK(access.addMovableBody(Vec2{0.5f, 0.2f}, 1.0f, 1.0f, Vec2{}, inf) == -1);
            body = access.addMovableBody(Vec2{0.5f, 0.2f}, 1.0f, 1.0f);
            access.addSolidOutline(Vec2{0.5f, 0.2f}, Vec2{0.0f, -1.0f}, nan, body);
            access.addSolidOutline(Vec2{0.5f, nan}, Vec2{0.0f, -1.0f}, 0.01f, body);
            access.addSolidOutline(Vec2{0.5f, 0.2f}, Vec2{0.0f, -1.0f}, 0.01f, 42);  // unknown body
            CHECK(access.solidOutlines().empty());
        }
        void collide(SubstepAccess&) override {}
        void advance(SubstepAccess&, float) override {}
        void finishStep(SubstepAccess&) override {}
    };
    WorldDef def;
    def.particleSpacing = 0.02f;
    def.container.enabled = true;
    def.container.box = Aabb{{0.0f, 0.0f}, {1.0f, 1.0f}};
    def.solver.coarseProjection = true;
    auto w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {1.0f, 0.4f}}, FillDef{}));
    BadCollider collider;
    for (int k = 0; k < 20; ++k) REQUIRE(w->step(kFrame, &collider));
    for (int i = 0; i < w->particleCount(); ++i) REQUIRE(isFinite(w->positions()[i]));
}
