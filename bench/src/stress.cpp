// `fluid-bench stress` (see stress.h).
#include "stress.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <box2d/box2d.h>

#include "scenes/energy.h"
#include "scenes/scene_registry.h"

namespace bench {

std::string StressCell::failure() const {
    if (!error.empty()) return "step failed: " + error;
    std::string why;
    auto add = [&why](const std::string& part) { why += (why.empty() ? "" : ", ") + part; };
    if (!finite) add("non-finite state");
    if (escaped > 0) add(std::to_string(escaped) + " escaped");
    if (insideBodies > 0) add(std::to_string(insideBodies) + " inside bodies");
    if (energyGrew()) {
        char text[64];
        std::snprintf(text, sizeof text, "energy grew by %.2f%%", 100.0 * energyGrowth);
        add(text);
    }
    return why;
}

std::vector<StressColumn> defaultStressColumns() {
    return {
        {"dam_break", "dam_break", 3000, 2.0, 0.0},
        {"heavy_crate", "heavy_crate", 3000, 2.0, 0.0},
        {"projectile", "projectile", 4000, 1.5, 0.0},
        {"jelly_squeeze", "jelly_squeeze", 1200, 2.0, 0.0},
        {"far_dam_break", "dam_break", 3000, 2.0, 10000.0},
        {"spawn_overlap", "spawn_overlap", 10000, 1.5, 0.0},
    };
}

StressCell runStressCell(const StressColumn& column, float dt, float stiffnessScale, double timeScale,
                         double particleScale) {
    using Clock = std::chrono::steady_clock;
    StressCell cell;
    cell.column = column.name;
    cell.dt = dt;
    cell.stiffnessScale = stiffnessScale;
    scenes::SceneOptions options;
    options.dt = dt;
    options.stiffnessScale = stiffnessScale;
    options.particles = std::max(1, static_cast<int>(std::lround(column.particles * particleScale)));
    options.originX = column.originX;
    auto created = scenes::createScene(column.scene, options);
    if (!created) {
        cell.error = created.status.message();
        return cell;
    }
    scenes::Scene& scene = *created.value;
    const double g = std::fabs(scenes::Scene::kGravity);
    auto energy = [&]() {
        return scenes::measureEnergy(scene.world(), scene.box2dWorld(), g, scene.energyReference());
    };
    const scenes::Energy start = energy();
    cell.initialEnergy = start.total();
    cell.particles = scene.world().particleCount();
    cell.frames = scenes::framesFor(column.seconds * timeScale, dt);
    scene.planSteps(cell.frames);

    // Energy is watched from the first frame at or after the scene's own work ends: from then on nothing
    // adds energy, so the total may never exceed what it was then. It may rise above an earlier low:
    // the fluid's compression stores energy this measure does not see (its stiffness is re-chosen every
    // step, so it has no fixed potential) and gives it back; that rebound is reported, not judged.
    // The first frame always counts as the spawn's work: a lattice fill sits at rest density, not in
    // balance with gravity and its free surface, and the pressure it releases is not in the measure.
    const double watchFrom = std::max(scene.externalWorkUntil(), double(dt));
    bool watching = false;
    double watchStart = start.total(), lowest = start.total();
    const Clock::time_point begin = Clock::now();
    for (int frame = 1; frame <= cell.frames; ++frame) {
        const fluid::Status status = scene.step();
        if (!status) {
            cell.error = status.message();
            break;
        }
        const fluid::StepProfile& profile = scene.world().profile();
        cell.maxSubsteps = std::max(cell.maxSubsteps, profile.substeps);
        cell.stiffnessCapped = cell.stiffnessCapped || profile.stiffnessCapped;
        const scenes::Energy e = energy();
        if (!std::isfinite(e.total())) {
            cell.finite = false;
            break;
        }
        cell.peakKineticRatio = std::max(cell.peakKineticRatio, e.kinetic() / cell.initialEnergy);
        if (!watching && scene.world().time() >= watchFrom * (1.0 - 1e-6)) {
            watching = true;
            watchStart = lowest = e.total();
            continue;
        }
        if (!watching) continue;
        lowest = std::min(lowest, e.total());
        cell.energyGrowth = std::max(cell.energyGrowth, (e.total() - watchStart) / watchStart);
        cell.rebound = std::max(cell.rebound, (e.total() - lowest) / watchStart);
    }
    cell.wallSeconds = std::chrono::duration<double>(Clock::now() - begin).count();
    cell.finite = cell.finite && scene.measures().finite();
    cell.escaped = scene.measures().maxEscaped();
    cell.insideBodies = scene.maxInsideBodies();
    return cell;
}

std::vector<StressCell> runStressMatrix(const StressOptions& options) {
    const std::vector<StressColumn> columns = options.columns.empty() ? defaultStressColumns() : options.columns;
    std::vector<StressCell> cells;
    const std::size_t total = options.dts.size() * options.stiffness.size() * columns.size();
    for (float dt : options.dts) {
        for (float k : options.stiffness) {
            for (const StressColumn& column : columns) {
                StressCell cell = runStressCell(column, dt, k, options.timeScale, options.particleScale);
                std::fprintf(stderr, "  [%zu/%zu] dt 1/%.0f s, stiffness x%g, %-14s %s (%.1f s)\n", cells.size() + 1,
                             total, 1.0 / dt, k, column.name.c_str(), cell.passed() ? "ok" : "FAIL",
                             cell.wallSeconds);
                cells.push_back(std::move(cell));
            }
        }
    }
    return cells;
}

}  // namespace bench
