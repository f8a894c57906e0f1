// A settled pool: nothing leaves the container, kinetic energy only decays, pressure grows linearly
// with depth (Clavet's P + PNear), and the interior density error is near the solver's target.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "test_scenes.h"

using namespace fluid;

namespace {

struct Pool {
    std::unique_ptr<World> world;
    float width = 1.0f, depth = 0.5f;
};

Pool makePool() {
    Pool p;
    WorldDef def;
    def.particleSpacing = 0.0125f;  // 74 x 42 particles, 16 interaction radii deep
    def.container.enabled = true;
    def.container.box = Aabb{{0.0f, 0.0f}, {p.width, 2.0f * p.depth}};
    p.world = testing::makeWorld(def);
    REQUIRE(p.world->fillBox(Aabb{{0.0f, 0.0f}, {p.width, p.depth}}, FillDef{}).value == testing::boxFillCount(1.0, 0.5, 0.0125));
    return p;
}

// Mean of x over the interior particles whose height lies in [y0, y1).
struct LinearFit {
    double slope = 0.0, intercept = 0.0, r2 = 0.0;
};

LinearFit fit(const std::vector<double>& x, const std::vector<double>& y) {
    const double n = static_cast<double>(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i], syy += y[i] * y[i];
    }
    LinearFit f;
    f.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    f.intercept = (sy - f.slope * sx) / n;
    const double r = (n * sxy - sx * sy) / std::sqrt((n * sxx - sx * sx) * (n * syy - sy * sy));
    f.r2 = r * r;
    return f;
}

}  // namespace

TEST_CASE("settled pool: contained, energy decays, hydrostatic pressure", "[fluid][pool]") {
    Pool pool = makePool();
    World& w = *pool.world;
    const float dt = 1.0f / 60.0f;
    // 3 s to settle: the lattice compresses under its weight and the kinetic energy peaks.
    double peak = 0.0;
    for (int k = 0; k < 180; ++k) {
        REQUIRE(w.step(dt));
        peak = std::max(peak, testing::kineticEnergy(w));
    }

    // Over the next 2 s kinetic energy, averaged over half-second blocks, never grows by over 1%,
    // except within the settled pool's noise floor: below 1% of the settling peak a block may
    // fluctuate (the resting lattice keeps a jitter whose size depends on float rounding, so on the
    // compiler's code generation: 0.003 J in a Release build, up to 0.04 J with sanitizers).
    std::vector<double> blocks;
    double acc = 0.0;
    for (int k = 1; k <= 120; ++k) {
        REQUIRE(w.step(dt));
        acc += testing::kineticEnergy(w);
        if (k % 30 == 0) blocks.push_back(acc / 30.0), acc = 0.0;
        const Aabb b = w.bounds();
        const float r = 0.5f * w.spacing();
        REQUIRE(b.lower.x >= r - 1e-5f);
        REQUIRE(b.upper.x <= pool.width - r + 1e-5f);
        REQUIRE(b.lower.y >= r - 1e-5f);
    }
    for (std::size_t b = 1; b < blocks.size(); ++b) {
        INFO("kinetic energy block " << b << ": " << blocks[b] << " J after " << blocks[b - 1] << " J (settling peak "
                                     << peak << " J)");
        CHECK(blocks[b] <= std::max(1.01 * blocks[b - 1], 0.01 * peak));
    }

    // Hydrostatics: interior pressure (P + PNear) against depth below the free surface.
    std::vector<float> pressure, density;
    w.computePressures(pressure);
    w.computeDensities(density);
    const float h = w.interactionRadius();
    float surface = 0.0f;
    for (int i = 0; i < w.particleCount(); ++i) surface = std::max(surface, w.positions()[i].y);
    // Interior particles binned by depth (bins of width h), as DESIGN.md's hydrostatic fit does.
    // Interior here is 2h from the walls: walls have no boundary particles, so the layer next to a
    // wall lacks neighbours and its low density lowers the pressure of everything within its reach.
    const int binCount = static_cast<int>(surface / h);
    std::vector<double> binSum(static_cast<std::size_t>(binCount), 0.0), binN(static_cast<std::size_t>(binCount), 0.0);
    double densityError = 0.0;
    int interior = 0;
    for (int i = 0; i < w.particleCount(); ++i) {
        const Vec2 p = w.positions()[i];
        if (p.x < 2 * h || p.x > pool.width - 2 * h || p.y < 2 * h || p.y > surface - h) continue;
        const int bin = std::min(binCount - 1, static_cast<int>((surface - p.y) / h));
        binSum[static_cast<std::size_t>(bin)] += pressure[static_cast<std::size_t>(i)];
        binN[static_cast<std::size_t>(bin)] += 1.0;
        densityError += std::fabs(density[static_cast<std::size_t>(i)] / w.restDensity(0) - 1.0f);
        ++interior;
    }
    REQUIRE(interior > 1200);
    std::vector<double> depth, value;
    for (int b = 0; b < binCount; ++b)
        if (binN[static_cast<std::size_t>(b)] > 0) {
            depth.push_back((b + 0.5) * h);
            value.push_back(binSum[static_cast<std::size_t>(b)] / binN[static_cast<std::size_t>(b)]);
        }
    REQUIRE(depth.size() >= 10);
    const LinearFit f = fit(depth, value);
    densityError /= interior;
    INFO("pressure slope " << f.slope << " m/s^2 per m, R^2 " << f.r2 << ", mean density error " << densityError);
    CHECK(f.r2 > 0.95);
    CHECK(f.slope > 0.0);
    // Compression law: mean error near the target (the law is an estimate; allow a factor 2).
    const float target = w.def().solver.targetDensityError;
    WARN("mean interior density error " << densityError << " (target " << target << ")");
    CHECK(densityError < 2.0 * target);
}
