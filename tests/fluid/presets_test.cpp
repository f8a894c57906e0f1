// Solver presets: names round-trip, and the presets trade cost for compression in the promised order:
// a settled pool compresses most under `fast`, least under `accurate`, and stays in its tank under all.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <fluid/presets.h>

#include "test_scenes.h"

using namespace fluid;

namespace {

// Mean |rho / rho0 - 1| over the interior (2h from walls and floor, h below the surface) of a pool
// 0.5 m wide and 1 m deep settled for 2 s under the given solver settings. At this depth the fast
// preset's 16-substep cap binds (balanced wants about 30 substeps).
double settledCompression(const SolverDef& solver) {
    WorldDef def;
    def.particleSpacing = 0.0125f;
    def.solver = solver;
    def.container.enabled = true;
    def.container.box = Aabb{{0.0f, 0.0f}, {0.5f, 1.5f}};
    std::unique_ptr<World> w = testing::makeWorld(def);
    REQUIRE(w->fillBox(Aabb{{0.0f, 0.0f}, {0.5f, 1.0f}}, FillDef{}).value == testing::boxFillCount(0.5, 1.0, 0.0125));
    for (int k = 0; k < 120; ++k) REQUIRE(w->step(1.0f / 60.0f));
    std::vector<float> density;
    w->computeDensities(density);
    const float h = w->interactionRadius();
    float surface = 0.0f;
    for (int i = 0; i < w->particleCount(); ++i) {
        const Vec2 p = w->positions()[i];
        REQUIRE(std::isfinite(p.x));
        REQUIRE(std::isfinite(p.y));
        REQUIRE(p.x >= 0.0f);
        REQUIRE(p.x <= 0.5f);
        REQUIRE(p.y >= 0.0f);
        surface = std::max(surface, p.y);
    }
    double sum = 0.0;
    int n = 0;
    for (int i = 0; i < w->particleCount(); ++i) {
        const Vec2 p = w->positions()[i];
        if (p.x < 2 * h || p.x > 0.5f - 2 * h || p.y < 2 * h || p.y > surface - h) continue;
        sum += std::fabs(density[static_cast<std::size_t>(i)] / w->restDensity(0) - 1.0f);
        ++n;
    }
    REQUIRE(n > 1000);
    return sum / n;
}

}  // namespace

TEST_CASE("preset names round-trip and unknown names are refused", "[fluid][presets]") {
    for (SolverPreset p : {SolverPreset::fast, SolverPreset::balanced, SolverPreset::accurate}) {
        SolverPreset back = SolverPreset::fast;
        REQUIRE(presetFromName(presetName(p), back));
        CHECK(back == p);
    }
    SolverPreset untouched = SolverPreset::balanced;
    CHECK_FALSE(presetFromName("fastest", untouched));
    CHECK_FALSE(presetFromName(nullptr, untouched));
    CHECK(untouched == SolverPreset::balanced);
}

TEST_CASE("presets order compression: fast compresses most, accurate least", "[fluid][presets]") {
    const double fast = settledCompression(solverPreset(SolverPreset::fast));
    const double balanced = settledCompression(solverPreset(SolverPreset::balanced));
    const double accurate = settledCompression(solverPreset(SolverPreset::accurate));
    INFO("mean interior compression: fast " << fast << ", balanced " << balanced << ", accurate " << accurate);
    CHECK(fast > balanced);
    CHECK(balanced > accurate);
    CHECK(accurate < 0.01);
}
