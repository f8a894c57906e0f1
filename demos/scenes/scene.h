// The scene interface shared by fluid-demo, the tests and the benchmarks: a scene builds its own
// fluid::World from SceneOptions, declares its tank, and measures itself after every step.
#pragma once

#include <memory>

#include <fluid/world.h>

#include "scenes/json_writer.h"
#include "scenes/run_measures.h"
#include "scenes/scene_bounds.h"
#include "scenes/scene_options.h"

namespace scenes {

class Scene {
public:
    virtual ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    /// Registry name, e.g. "dam_break".
    virtual const char* name() const = 0;
    /// Particles the scene aims at when SceneOptions::particles is 0.
    virtual int defaultParticles() const = 0;
    /// Frames a run lasts by default at options().dt.
    virtual int defaultSteps() const = 0;

    fluid::World& world() { return *world_; }
    const fluid::World& world() const { return *world_; }
    const SceneBounds& bounds() const { return bounds_; }
    const SceneOptions& options() const { return options_; }

    /// Tells the shared measures how long the run will be (defaultSteps() unless called), so that the
    /// density error is sampled over the last simulated second only. Call before the first step.
    void planSteps(int steps);
    int plannedSteps() const { return measures_.plannedSteps(); }

    /// Advances one frame: World::step(options().dt), then the shared measures and the scene's own
    /// per-frame hook. Returns the library's status (the world is left as the library left it).
    fluid::Status step();
    /// Wall time of the last World::step call alone, without the measures [ms].
    double lastStepMilliseconds() const { return lastStepMilliseconds_; }
    /// Steps taken so far.
    int stepsTaken() const { return stepsTaken_; }

    /// The measures every scene takes the same way (escaped, max speed, finite, density error).
    const RunMeasures& measures() const { return measures_; }

    /// Writes the scene's own figures as one JSON object (the `metrics` of fluid-demo's summary).
    virtual void writeMetrics(JsonWriter& json) const = 0;

    /// Builds a scene of type S (a Scene subclass constructible from SceneOptions).
    template <class S>
    static fluid::Result<std::unique_ptr<Scene>> make(const SceneOptions& options) {
        std::unique_ptr<Scene> scene(new S(options));
        fluid::Status status = scene->initialize();
        if (!status) return {nullptr, status};
        return {std::move(scene), fluid::Status::ok()};
    }

protected:
    explicit Scene(const SceneOptions& options) : options_(options) {}

    /// Creates the world and its particles, calls setBounds; called once by make().
    virtual fluid::Status build() = 0;
    /// Called after every step, after the shared measures, to sample the scene's own figures.
    virtual void afterStep() {}

    /// Particles to aim at: options().particles, or defaultParticles() when that is 0.
    int particleTarget() const;
    /// Spacing that puts about `particles` particles on a square lattice in a box of `area` [m^2], rounded
    /// so that a whole number of spacings spans `length` [m] (a box side the scene needs filled exactly):
    /// length / round(length / sqrt(area / particles)).
    static float latticeSpacing(float area, int particles, float length);
    /// A WorldDef at the given spacing with the options applied (substeps override).
    fluid::WorldDef worldDef(float spacing) const;
    /// Creates the scene's world; fails with the library's message.
    fluid::Status createWorld(const fluid::WorldDef& def);
    void setBounds(const SceneBounds& bounds) { bounds_ = bounds; }

private:
    fluid::Status initialize();

    SceneOptions options_;
    std::unique_ptr<fluid::World> world_;
    SceneBounds bounds_;
    RunMeasures measures_;
    int stepsTaken_ = 0;
    double lastStepMilliseconds_ = 0.0;
};

}  // namespace scenes
