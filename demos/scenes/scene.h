// The scene interface shared by fluid-demo, the tests and the benchmarks: a scene builds its own
// fluid::World from SceneOptions (or a b2World with a coupled fluid world on it), declares its tank,
// and measures itself after every step.
#pragma once

#include <memory>

#include <fluid/world.h>

#include "scenes/json_writer.h"
#include "scenes/run_measures.h"
#include "scenes/scene_bounds.h"
#include "scenes/scene_options.h"

// Box2D and the coupling stay out of this header: a fluid-only user of the scenes sees no Box2D type.
class b2World;
namespace coupling {
class CoupledWorld;
}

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

    /// The fluid: the scene's own world, or the coupled world's fluid in a scene with Box2D bodies.
    fluid::World& world() { return *fluid_; }
    const fluid::World& world() const { return *fluid_; }
    /// The b2World the scene owns, or null for a fluid-only scene (e.g. for drawing its fixtures).
    b2World* box2dWorld() { return box2d_.get(); }
    const b2World* box2dWorld() const { return box2d_.get(); }
    /// The coupled world stepping fluid and bodies together, or null for a fluid-only scene.
    coupling::CoupledWorld* coupledWorld() { return coupled_.get(); }
    const coupling::CoupledWorld* coupledWorld() const { return coupled_.get(); }
    const SceneBounds& bounds() const { return bounds_; }
    const SceneOptions& options() const { return options_; }

    /// Tells the shared measures how long the run will be (defaultSteps() unless called), so that the
    /// density error is sampled over the last simulated second only. Call before the first step.
    void planSteps(int steps);
    int plannedSteps() const { return measures_.plannedSteps(); }

    /// Advances one frame: the scene's beforeStep hook, World::step(options().dt) (CoupledWorld::step in a
    /// scene with bodies), then the shared measures and the scene's own afterStep hook. Returns the
    /// library's status (the world is left as the library left it).
    fluid::Status step();
    /// Wall time of the last World::step (or CoupledWorld::step) call alone, without hooks and measures [ms].
    double lastStepMilliseconds() const { return lastStepMilliseconds_; }
    /// Steps taken so far.
    int stepsTaken() const { return stepsTaken_; }

    /// The measures every scene takes the same way (escaped, max speed, finite, density error).
    const RunMeasures& measures() const { return measures_; }

    /// Dynamic plus kinematic bodies of the scene's b2World (0 without one).
    int bodyCount() const;
    /// Particles inside bodies after the last step: CoupledWorld::countParticlesInside(0.1 spacing) plus
    /// countBehindSolidWalls(); 0 without bodies.
    int lastInsideBodies() const { return lastInsideBodies_; }
    /// The most particles inside bodies after any step (fluid-demo's `inside_bodies`).
    int maxInsideBodies() const { return maxInsideBodies_; }
    /// Whether a point lies within `distance` [m] of a non-sensor fixture of the scene's b2World (or
    /// inside one), by Box2D's own distance routine; false without a b2World. The density error leaves
    /// such particles out (DESIGN.md, "Measures": interior = far from walls and bodies).
    bool nearBody(fluid::Vec2 point, float distance) const;

    /// Writes the scene's own figures as one JSON object (the `metrics` of fluid-demo's summary).
    virtual void writeMetrics(JsonWriter& json) const = 0;

    /// Gravity of every scene, along y [m/s^2].
    static constexpr float kGravity = -9.81f;

    /// Simulated time until which the scene itself does work on fluid and bodies (spawning into a body,
    /// driving a kinematic one) [s]; after it, the mechanical energy may only fall. 0 = from the start.
    virtual double externalWorkUntil() const { return 0.0; }
    /// Height potential energy is measured from: the tank's floor [m].
    double energyReference() const { return bounds_.tank.lower.y; }

    /// Builds a scene of type S (a Scene subclass constructible from SceneOptions).
    template <class S>
    static fluid::Result<std::unique_ptr<Scene>> make(const SceneOptions& options) {
        std::unique_ptr<Scene> scene(new S(options));
        fluid::Status status = scene->initialize();
        if (!status) return {nullptr, status};
        return {std::move(scene), fluid::Status::ok()};
    }

protected:
    explicit Scene(const SceneOptions& options);

    /// Creates the world and its particles, calls setBounds; called once by make().
    virtual fluid::Status build() = 0;
    /// Called at the start of every frame, before the step: drive kinematic bodies, drain particles.
    virtual void beforeStep() {}
    /// Called after every step, after the shared measures, to sample the scene's own figures.
    virtual void afterStep() {}
    /// Particles behind a wall the scene declares solid (e.g. below a chain floor), counted toward
    /// inside_bodies after every step; 0 unless a scene overrides it.
    virtual int countBehindSolidWalls() const { return 0; }

    /// Particles to aim at: options().particles, or defaultParticles() when that is 0.
    int particleTarget() const;
    /// Spacing that puts about `particles` particles (one per spacing^2) in a box of `area` [m^2], rounded
    /// so that a whole number of spacings spans `length` [m] (a box side the scene needs filled exactly):
    /// length / round(length / sqrt(area / particles)).
    static float latticeSpacing(float area, int particles, float length);
    /// A WorldDef at the given spacing with the options applied (substeps override).
    fluid::WorldDef worldDef(float spacing) const;
    /// Creates the scene's world; fails with the library's message.
    fluid::Status createWorld(const fluid::WorldDef& def);
    /// Gravity of the b2World of a scene with bodies [m/s^2] (the coupled fluid takes it from there).
    /// Creates the scene's b2World (gravity (0, kGravity)) and a coupling::CoupledWorld on it from def;
    /// world() is then the coupled fluid and every frame calls CoupledWorld::step. Fails with the
    /// library's message.
    fluid::Status createCoupledWorld(const fluid::WorldDef& def);
    /// A coupled world for a tank scene: the fluid's container is the tank (it holds the fluid) and a
    /// static Box2D floor and walls of the given thickness [m] in kTankCategory hold the bodies; the
    /// scene's fluid materials leave that category out of their mask (waterIgnoringTank()).
    fluid::Status createTankWorld(float spacing, const fluid::Aabb& tank, float wallThickness);
    /// Creates the tank scenes' water (waterIgnoringTank(), 1000 kg/m^2) and fills the box with it;
    /// returns the material, or the library's error.
    fluid::Result<fluid::MaterialId> fillWater(const fluid::Aabb& box);
    /// The scene's b2World; only after createCoupledWorld succeeded.
    b2World& box2d() { return *box2d_; }
    const b2World& box2d() const { return *box2d_; }
    void setBounds(const SceneBounds& bounds) { bounds_ = bounds; }

private:
    fluid::Status initialize();

    SceneOptions options_;
    std::unique_ptr<fluid::World> world_;                // fluid-only scenes
    std::unique_ptr<b2World> box2d_;                     // scenes with bodies; outlives coupled_
    std::unique_ptr<coupling::CoupledWorld> coupled_;    // (members are destroyed in reverse order)
    fluid::World* fluid_ = nullptr;                      // world_ or coupled_->fluid()
    int lastInsideBodies_ = 0;
    int maxInsideBodies_ = 0;
    SceneBounds bounds_;
    RunMeasures measures_;
    int stepsTaken_ = 0;
    double lastStepMilliseconds_ = 0.0;
};

}  // namespace scenes
