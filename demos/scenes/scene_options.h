// Options a scene is created with (fluid-demo's flags, a test's or a benchmark's settings).
#pragma once

#include <optional>
#include <string>

#include <fluid/world_def.h>

namespace scenes {

/// What a caller may ask of a scene. Every scene accepts every option; one that does not apply is ignored.
struct SceneOptions {
    /// About how many particles to create; the scene scales its particle spacing to match. 0 = the scene's default.
    int particles = 0;
    /// Frame length passed to every World::step [s], > 0.
    float dt = 1.0f / 60.0f;
    /// The solver settings every scene's world starts from (a preset's, or a benchmark's sweep point).
    fluid::SolverDef solver;
    /// Substeps per frame: 0 = keep solver.substeps (adaptive unless it says otherwise), else a fixed count.
    int substeps = 0;
    /// Threads of the fluid world's step (WorldDef::threads), >= 1; results do not depend on it.
    int threads = 1;
    /// Number of rigid crates for scenes with crates (floating_crates), >= 0; -1 = the scene's default.
    int crates = -1;
    /// Factor on the solver's automatic stiffness (SolverDef::stiffnessScale), > 0; multiplies solver's.
    float stiffnessScale = 1.0f;
    /// Where the fluid world's local origin lies in the game's coordinates (WorldDef::origin) [m]: a
    /// scene far from zero keeps the same local numbers.
    double originX = 0.0;
    double originY = 0.0;
    /// Build spring objects as plain fluid (same particles, no springs), to measure what springs cost.
    bool noSprings = false;
    /// SolverDef::coarseProjection over the solver's (or preset's) choice: 1 on, 0 off, -1 keep it.
    int projection = -1;
    /// Pressure method of the scene's world (SolverDef::pressureMethod), set after the preset; empty =
    /// the preset's or `solver`'s.
    std::optional<fluid::PressureMethod> pressureMethod;
    /// Relaxation iterations per substep of the method in use, set after the preset: Jacobi iterations
    /// for positionBased (SolverDef::positionBased.iterations), else Gauss-Seidel sweeps
    /// (SolverDef::relaxationIterations); 0 = keep the preset's or `solver`'s.
    int iterations = 0;
    /// The tank scenes' water (Scene::fillWater): MaterialDef::cohesion and nearStiffnessRatio; -1 =
    /// the scene's (the library's defaults).
    float waterCohesion = -1.0f;
    float waterNearRatio = -1.0f;
    /// Name of a library preset ("fast", "balanced", "accurate"): the scene's solver is fluid::solverPreset
    /// of it instead of `solver`; empty = use `solver`.
    std::string preset;
};

}  // namespace scenes
