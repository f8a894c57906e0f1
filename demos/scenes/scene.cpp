// The scene base: option checks, world creation (fluid-only or coupled to a b2World), and the step
// with its shared measures (see scene.h).
#include "scenes/scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <box2d/box2d.h>
#include <coupling/coupled_world.h>
#include <fluid/presets.h>

#include "scenes/body_queries.h"

namespace scenes {
namespace {

fluid::Status checkOptions(const SceneOptions& o) {
    if (o.particles < 0)
        return fluid::Status::error("SceneOptions.particles must be >= 0 (got " + std::to_string(o.particles) + ")");
    if (!std::isfinite(o.dt) || o.dt <= 0.0f)
        return fluid::Status::error("SceneOptions.dt must be a positive number of seconds (got " + std::to_string(o.dt) + ")");
    if (o.substeps < 0)
        return fluid::Status::error("SceneOptions.substeps must be >= 0 (got " + std::to_string(o.substeps) + ")");
    if (o.threads < 1 || o.threads > 256)
        return fluid::Status::error("SceneOptions.threads must be between 1 and 256 (got " + std::to_string(o.threads) + ")");
    fluid::SolverPreset preset;
    if (!o.preset.empty() && !fluid::presetFromName(o.preset.c_str(), preset))
        return fluid::Status::error("SceneOptions.preset must be fast, balanced or accurate (got " + o.preset + ")");
    if (o.iterations < 0)
        return fluid::Status::error("SceneOptions.iterations must be >= 0 (got " + std::to_string(o.iterations) + ")");
    if (o.crates < -1)
        return fluid::Status::error("SceneOptions.crates must be >= 0, or -1 for the scene's default (got " +
                                    std::to_string(o.crates) + ")");
    return fluid::Status::ok();
}

}  // namespace

Scene::Scene(const SceneOptions& options) : options_(options) {}

Scene::~Scene() = default;

fluid::Status Scene::initialize() {
    fluid::Status status = checkOptions(options_);
    if (!status) return status;
    status = build();
    if (!status) return status;
    if (!fluid_) return fluid::Status::error(std::string("scene ") + name() + " built no world");
    measures_.begin(defaultSteps(), options_.dt);
    return fluid::Status::ok();
}

void Scene::planSteps(int steps) { measures_.begin(steps, options_.dt); }

fluid::Status Scene::step() {
    using Clock = std::chrono::steady_clock;
    beforeStep();
    const Clock::time_point start = Clock::now();
    fluid::Status status = coupled_ ? coupled_->step(options_.dt) : fluid_->step(options_.dt);
    lastStepMilliseconds_ = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (!status) return status;
    ++stepsTaken_;
    if (coupled_) {
        measures_.sample(*fluid_, bounds_, stepsTaken_,
                         [this](fluid::Vec2 p, float distance) { return nearBody(p, distance); });
        lastInsideBodies_ = coupled_->countParticlesInside(0.1f * fluid_->spacing()) + countBehindSolidWalls();
        maxInsideBodies_ = std::max(maxInsideBodies_, lastInsideBodies_);
    } else {
        measures_.sample(*fluid_, bounds_, stepsTaken_);
    }
    afterStep();
    return status;
}

int Scene::bodyCount() const { return box2d_ ? countMovingBodies(*box2d_) : 0; }

bool Scene::nearBody(fluid::Vec2 point, float distance) const {
    return box2d_ && nearFixture(*box2d_, b2Vec2(point.x, point.y), distance);
}

int Scene::particleTarget() const {
    return options_.particles > 0 ? options_.particles : defaultParticles();
}

float Scene::latticeSpacing(float area, int particles, float length) {
    const double ideal = std::sqrt(double(area) / double(std::max(1, particles)));
    const double count = std::max(1.0, std::round(double(length) / ideal));
    return static_cast<float>(double(length) / count);
}

fluid::WorldDef Scene::worldDef(float spacing) const {
    fluid::WorldDef def;
    def.particleSpacing = spacing;
    fluid::SolverPreset preset;
    def.solver = fluid::presetFromName(options_.preset.c_str(), preset) ? fluid::solverPreset(preset) : options_.solver;
    if (options_.substeps > 0) def.solver.substeps = options_.substeps;
    def.solver.stiffnessScale *= options_.stiffnessScale;
    if (options_.projection >= 0) def.solver.coarseProjection = options_.projection == 1;
    if (options_.pressureMethod) def.solver.pressureMethod = *options_.pressureMethod;
    if (options_.iterations > 0) {
        if (def.solver.pressureMethod == fluid::PressureMethod::positionBased)
            def.solver.positionBased.iterations = options_.iterations;
        else
            def.solver.relaxationIterations = options_.iterations;
    }
    def.origin = fluid::Vec2d{options_.originX, options_.originY};
    def.threads = options_.threads;
    return def;
}

fluid::Status Scene::createWorld(const fluid::WorldDef& def) {
    fluid::Result<std::unique_ptr<fluid::World>> result = fluid::World::create(def);
    if (!result) return result.status;
    world_ = std::move(result.value);
    fluid_ = world_.get();
    return fluid::Status::ok();
}

fluid::Status Scene::createTankWorld(float spacing, const fluid::Aabb& tank, float wallThickness) {
    fluid::WorldDef def = worldDef(spacing);
    def.container.enabled = true;
    def.container.box = tank;
    fluid::Status status = createCoupledWorld(def);
    if (status) createStaticTank(box2d(), tank, wallThickness);
    return status;
}

fluid::Result<fluid::MaterialId> Scene::fillWater(const fluid::Aabb& box) {
    fluid::MaterialDef def = waterIgnoringTank();
    if (options().waterCohesion >= 0.0f) def.cohesion = options().waterCohesion;
    if (options().waterNearRatio >= 0.0f) def.nearStiffnessRatio = options().waterNearRatio;
    fluid::Result<fluid::MaterialId> water = world().createMaterial(def);
    if (!water) return water;
    fluid::FillDef fill;
    fill.material = water.value;
    const fluid::Result<int> filled = world().fillBox(box, fill);
    if (!filled) return {water.value, filled.status};
    return water;
}

fluid::Status Scene::createCoupledWorld(const fluid::WorldDef& def) {
    auto box2d = std::make_unique<b2World>(b2Vec2(0.0f, kGravity));
    fluid::Result<std::unique_ptr<coupling::CoupledWorld>> result = coupling::CoupledWorld::create(box2d.get(), def);
    if (!result) return result.status;
    box2d_ = std::move(box2d);
    coupled_ = std::move(result.value);
    fluid_ = &coupled_->fluid();
    return fluid::Status::ok();
}

}  // namespace scenes
