// `fluid-bench pareto`: run time against error (issue 5). Each sweep point is a SolverDef; every point
// runs the same scenes and records each scene's error and its cost in ms per simulated second:
//   compressibility  pool_at_rest (20k): mean and max interior density error over the last second;
//   dam-break front  dam_break (10k): largest deviation of Z(T), T <= 3, from Koshizuka & Oka 1996 and
//                    from a converged reference run of the same scene (smallest error target, two sweeps);
//   buoyancy         floating_crates (10k, 6 crates): largest Archimedes error of the floating crates;
//   elasticity       jelly_drop (3k): largest shape-recovery error over the last second;
//   momentum         zero_gravity (3k): largest drift of the total momentum.
// Every scene also reports whether it stayed finite, in its tank and out of the bodies.
#pragma once

#include <string>
#include <vector>

#include <fluid/world_def.h>

namespace bench {

struct ParetoPoint {
    std::string label;
    fluid::SolverDef solver;
    /// Factor on every scene's particle count (the spacing knob: 2 = a spacing 1/sqrt(2) as wide).
    /// Presets are chosen among the points at factor 1 only: a preset is solver settings, the spacing
    /// is the game's choice.
    double particleScale = 1.0;
    // Errors [-].
    double poolMeanError = 0.0, poolMaxError = 0.0;
    double frontVsExperiment = 0.0, frontVsReference = 0.0;
    double archimedesError = 0.0;
    double jellyError = 0.0;
    double momentumDrift = 0.0;
    // Cost of each scene [ms of wall time per simulated second], and substeps per 1/60 s frame.
    double poolCost = 0.0, damCost = 0.0, cratesCost = 0.0, jellyCost = 0.0, zeroGravityCost = 0.0;
    double poolSubsteps = 0.0;
    bool stable = true;  ///< every scene finite, nothing escaped, nothing inside a body
    std::string problems;
    bool onPoolFront = false;  ///< not beaten in both pool error and pool cost by another point
};

struct ParetoOptions {
    int poolParticles = 20000;
    double poolSeconds = 3.0;
    int damParticles = 10000;
    int cratesParticles = 10000;
    int jellyParticles = 3000;
    int zeroGravityParticles = 3000;
};

/// The sweep: error targets, relaxation sweeps and substep caps at the default particle counts, and
/// the default solver at half and twice the particle counts.
std::vector<ParetoPoint> defaultParetoSweep();

/// Runs the reference dam break, then every point; progress on stderr.
std::vector<ParetoPoint> runPareto(std::vector<ParetoPoint> points, const ParetoOptions& options);

}  // namespace bench
