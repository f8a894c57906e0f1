// Options a scene is created with (fluid-demo's flags, a test's or a benchmark's settings).
#pragma once

#include <string>

namespace scenes {

/// What a caller may ask of a scene. Every scene accepts every option; one that does not apply is ignored.
struct SceneOptions {
    /// About how many particles to create; the scene scales its particle spacing to match. 0 = the scene's default.
    int particles = 0;
    /// Frame length passed to every World::step [s], > 0.
    float dt = 1.0f / 60.0f;
    /// Substeps per frame: 0 = the solver's adaptive choice, else a fixed count.
    int substeps = 0;
    /// Worker threads. Accepted and stored; the library has no threads yet.
    int threads = 1;
    /// Number of rigid crates for scenes with crates (floating_crates), >= 0; -1 = the scene's default.
    int crates = -1;
    /// Factor on the solver's automatic stiffness (SolverDef::stiffnessScale), > 0.
    float stiffnessScale = 1.0f;
    /// Where the fluid world's local origin lies in the game's coordinates (WorldDef::origin) [m]: a
    /// scene far from zero keeps the same local numbers.
    double originX = 0.0;
    double originY = 0.0;
    /// Build spring objects as plain fluid (same particles, no springs), to measure what springs cost.
    bool noSprings = false;
    /// Name of a library preset ("fast", "balanced", "accurate"); empty = none. Stored; a no-op until presets exist.
    std::string preset;
};

}  // namespace scenes
