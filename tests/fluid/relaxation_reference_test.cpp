// The double density relaxation pass (relax_double_density.cpp: packed cell buffers, vectorised pair
// loops, an SSE2 or AVX2 copy picked at start-up) against a plain transcription of Clavet et al. 2005,
// Algorithm 2, in double precision with a brute-force neighbour search: one Gauss-Seidel sweep over
// the particles in the order the pass visits them (sorted index), for one material and for two
// materials of different mass. A Jacobi sweep, a missed neighbour or a wrong mass split moves particles
// by a sizeable share of their displacement; float rounding by about 1e-7 m.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "fluid/material_def.h"
#include "fluid/task_system.h"
#include "fluid/world_def.h"
#include "material_table.h"
#include "neighbor_grid.h"
#include "particle_store.h"
#include "passes/relax_double_density.h"
#include "passes/row_pipeline.h"

namespace {

struct DVec {
    double x = 0.0, y = 0.0;
};

constexpr float kSpacing = 0.02f;
constexpr float kRadius = 2.5f * kSpacing;
constexpr float kDt = 1.0f / 600.0f;
constexpr float kNearToPressure = 0.3f;

// Algorithm 2 over every particle in index order; neighbours by brute force over the current positions.
void referenceSweep(std::vector<DVec>& x, const fluid::ParticleStore& p, const fluid::MaterialTable& mt) {
    const double h = kRadius, dt2 = double(kDt) * double(kDt);
    const int n = static_cast<int>(x.size());
    for (int i = 0; i < n; ++i) {
        double rho = 0.0, rhoNear = 0.0;
        for (int j = 0; j < n; ++j) {
            if (j == i) continue;
            const double q = std::hypot(x[j].x - x[i].x, x[j].y - x[i].y) / h;
            if (q < 1.0) {
                rho += (1.0 - q) * (1.0 - q);
                rhoNear += (1.0 - q) * (1.0 - q) * (1.0 - q);
            }
        }
        const int m = p.material[i];
        const double nearPressure = double(mt.nearStiffness[m]) * rhoNear;
        double pressure = double(mt.stiffness[m]) * (rho - double(mt.pressureRest[m]));
        const double floor = -double(kNearToPressure) * nearPressure -
                             double(mt.cohesion[m]) * double(mt.stiffness[m]) * double(mt.pressureRest[m]);
        if (mt.cohesion[m] < 1.0f) pressure = std::max(pressure, floor);
        const double massI = mt.mass[m];
        DVec move;
        for (int j = 0; j < n; ++j) {
            if (j == i) continue;
            const double dx = x[j].x - x[i].x, dy = x[j].y - x[i].y;
            const double r = std::hypot(dx, dy), q = r / h;
            if (q >= 1.0) continue;
            const double d = dt2 * (pressure * (1.0 - q) + nearPressure * (1.0 - q) * (1.0 - q)) / r;
            const double shareJ = massI / (massI + double(mt.mass[p.material[j]]));
            x[j].x += shareJ * d * dx;
            x[j].y += shareJ * d * dy;
            move.x -= (1.0 - shareJ) * d * dx;
            move.y -= (1.0 - shareJ) * d * dy;
        }
        x[i].x += move.x;
        x[i].y += move.y;
    }
}

// A jittered, compressed block of particles relaxed once by the pass and once by the reference;
// returns the largest position difference, and the largest displacement in `moved`.
double sweepDifference(bool twoMaterials, double& moved) {
    fluid::MaterialTable mt;
    fluid::MaterialDef water;
    water.cohesion = 0.5f;  // exercises the pressure's lower clamp
    mt.add(water, kSpacing, 4.0f, 4.4f);
    fluid::MaterialDef heavy = water;
    heavy.density = 3000.0f;
    mt.add(heavy, kSpacing, 4.0f, 4.4f);
    mt.setStepStiffness(300.0f, 1.0e9f);

    std::mt19937 rng(11);
    std::uniform_real_distribution<float> jitter(-0.25f * kSpacing, 0.25f * kSpacing);
    fluid::ParticleStore p;
    const float pitch = 0.85f * kSpacing;  // compressed: pressure pushes apart
    for (int row = 0; row < 18; ++row)
        for (int col = 0; col < 30; ++col) {
            const fluid::Vec2 at{col * pitch + 0.5f * pitch * float(row % 2) + jitter(rng),
                                 row * 0.866f * pitch + jitter(rng)};
            const fluid::MaterialId m = twoMaterials && (row + col) % 3 == 0 ? 1 : 0;
            p.add(at, fluid::Vec2{}, m, 0u, 0u);
        }
    fluid::SerialTaskSystem serial;
    fluid::NeighborGrid grid;
    grid.build(p.position.data(), p.size(), kRadius);
    p.permute(grid.order(), serial);
    grid.build(p.position.data(), p.size(), kRadius);  // identity order now: cells hold sorted indices

    std::vector<DVec> reference;
    for (const fluid::Vec2& v : p.position) reference.push_back(DVec{v.x, v.y});
    const std::vector<DVec> start = reference;

    fluid::WorldDef def;
    fluid::RowPipeline rows;
    fluid::PassContext ctx{p, grid, mt, def};
    ctx.dt = kDt;
    ctx.radius = kRadius;
    ctx.spacing = kSpacing;
    ctx.nearToPressure = kNearToPressure;
    ctx.tasks = &serial;
    ctx.rows = &rows;
    std::vector<fluid::RelaxationScratch> scratch(1);
    fluid::relaxDoubleDensity(ctx, scratch);
    referenceSweep(reference, p, mt);

    double difference = 0.0;
    moved = 0.0;
    for (int i = 0; i < p.size(); ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        difference = std::max(difference, std::hypot(p.position[k].x - reference[k].x, p.position[k].y - reference[k].y));
        moved = std::max(moved, std::hypot(reference[k].x - start[k].x, reference[k].y - start[k].y));
    }
    return difference;
}

}  // namespace

TEST_CASE("double density relaxation equals Clavet's Algorithm 2 swept in the same order", "[fluid][relaxation]") {
    for (bool twoMaterials : {false, true}) {
        double moved = 0.0;
        const double difference = sweepDifference(twoMaterials, moved);
        INFO((twoMaterials ? "two materials" : "one material") << ": largest difference " << difference
                                                               << " m, largest displacement " << moved << " m");
        REQUIRE(moved > 0.05 * kSpacing);  // the sweep does real work
        CHECK(difference < 1e-5 * moved + 1e-6);
    }
}
