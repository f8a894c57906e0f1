// `fluid-bench stress`: the stability matrix of issue 5. Rows: frame dt x stiffness scale; columns:
// stress scenes. Each cell runs a scene and reports whether it stayed finite, kept every particle in the
// tank and out of the bodies, how high its kinetic energy peaked, and whether its energy ever grew once
// nothing did work on it (Clavet's scheme only dissipates, so growth is a failure). Energy: kinetic and
// gravitational of particles and dynamic bodies plus the springs' elastic energy (scenes/energy.h).
#pragma once

#include <string>
#include <vector>

namespace bench {

/// One column of the matrix: a registered scene with its settings.
struct StressColumn {
    std::string name;      ///< column title
    std::string scene;     ///< registered scene it runs
    int particles = 0;     ///< particle target
    double seconds = 2.0;  ///< simulated time per cell [s]
    double originX = 0.0;  ///< fluid world origin (far-from-zero column) [m]
};

/// What one cell measured.
struct StressCell {
    std::string column;
    float dt = 0.0f;
    float stiffnessScale = 1.0f;
    int frames = 0;
    int particles = 0;
    int maxSubsteps = 0;           ///< most substeps of any frame
    bool stiffnessCapped = false;  ///< some frame hit maxSubsteps and softened the fluid
    bool finite = true;
    int escaped = 0;               ///< most particles outside the tank after any frame
    int insideBodies = 0;          ///< most particles inside a body after any frame
    double initialEnergy = 0.0;    ///< total mechanical energy at t = 0 [J/m]
    double peakKineticRatio = 0.0; ///< largest kinetic energy over initialEnergy
    double energyGrowth = 0.0;     ///< largest rise above the energy when watching began, over that energy
    double rebound = 0.0;          ///< largest rise above the lowest energy so far, over the same (informative)
    double wallSeconds = 0.0;
    std::string error;             ///< the library's message when a step failed

    static constexpr double kGrowthTolerance = 0.01;
    bool energyGrew() const { return !(energyGrowth <= kGrowthTolerance); }
    bool passed() const { return error.empty() && finite && escaped == 0 && insideBodies == 0 && !energyGrew(); }
    /// Why the cell failed, empty when it passed.
    std::string failure() const;
};

struct StressOptions {
    std::vector<float> dts{1.0f / 30.0f, 1.0f / 60.0f, 1.0f / 120.0f, 1.0f / 240.0f};
    std::vector<float> stiffness{0.5f, 1.0f, 4.0f};
    std::vector<StressColumn> columns;  ///< empty: the full default set
    double timeScale = 1.0;             ///< factor on every column's simulated time (the trimmed test run)
    double particleScale = 1.0;         ///< factor on every column's particle count
};

/// The default columns: dam_break, a crate 1000x heavier than the water, a 40 m/s projectile, a jelly
/// squeezed between two bodies, a dam break 10 km from the origin, a 100 x 100 block spawned over a body.
std::vector<StressColumn> defaultStressColumns();

/// Runs one cell.
StressCell runStressCell(const StressColumn& column, float dt, float stiffnessScale, double timeScale,
                         double particleScale);

/// Runs the matrix, printing progress on stderr.
std::vector<StressCell> runStressMatrix(const StressOptions& options);

}  // namespace bench
