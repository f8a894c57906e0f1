// The scene base: option checks, world creation, and the step with its shared measures (see scene.h).
#include "scenes/scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace scenes {
namespace {

fluid::Status checkOptions(const SceneOptions& o) {
    if (o.particles < 0)
        return fluid::Status::error("SceneOptions.particles must be >= 0 (got " + std::to_string(o.particles) + ")");
    if (!std::isfinite(o.dt) || o.dt <= 0.0f)
        return fluid::Status::error("SceneOptions.dt must be a positive number of seconds (got " + std::to_string(o.dt) + ")");
    if (o.substeps < 0)
        return fluid::Status::error("SceneOptions.substeps must be >= 0 (got " + std::to_string(o.substeps) + ")");
    if (o.threads < 0)
        return fluid::Status::error("SceneOptions.threads must be >= 0 (got " + std::to_string(o.threads) + ")");
    return fluid::Status::ok();
}

}  // namespace

Scene::~Scene() = default;

fluid::Status Scene::initialize() {
    fluid::Status status = checkOptions(options_);
    if (!status) return status;
    status = build();
    if (!status) return status;
    if (!world_) return fluid::Status::error(std::string("scene ") + name() + " built no world");
    measures_.begin(defaultSteps(), options_.dt);
    return fluid::Status::ok();
}

void Scene::planSteps(int steps) { measures_.begin(steps, options_.dt); }

fluid::Status Scene::step() {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    fluid::Status status = world_->step(options_.dt);
    lastStepMilliseconds_ = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (!status) return status;
    ++stepsTaken_;
    measures_.sample(*world_, bounds_, stepsTaken_);
    afterStep();
    return status;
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
    def.solver.substeps = options_.substeps;
    return def;
}

fluid::Status Scene::createWorld(const fluid::WorldDef& def) {
    fluid::Result<std::unique_ptr<fluid::World>> result = fluid::World::create(def);
    if (!result) return result.status;
    world_ = std::move(result.value);
    return fluid::Status::ok();
}

}  // namespace scenes
