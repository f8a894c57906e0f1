// The dam-break surge front (DESIGN.md "Measures"): where the front is, and how far a simulated front
// history deviates from a tabulated experiment.
#pragma once

#include <vector>

#include <fluid/world.h>

#include "scenes/dam_break_experiment.h"

namespace scenes {

/// Front position from the left wall [m]: the largest x of particles less than two spacings above the
/// floor, plus half a spacing (the particle's radius), minus leftWallX. NaN when no particle is that low.
double measureFrontPosition(const fluid::World& world, float leftWallX, float floorY);

/// Linear interpolation of the series (t, z) at time t; t must be increasing. NaN outside [t0, tn].
double interpolateSeries(const std::vector<double>& t, const std::vector<double>& z, double at);

/// One tabulated point compared: the experiment's Z and the simulation's Z interpolated at its T.
struct FrontDeviation {
    double T = 0.0;
    double zExperiment = 0.0;
    double zSimulated = 0.0;     ///< NaN when the run did not reach T
    double relativeDeviation = 0.0;  ///< |zSimulated - zExperiment| / zExperiment, NaN when not reached
};

struct FrontComparison {
    std::vector<FrontDeviation> points;  ///< every tabulated 0 < T <= maxT
    double maxRelativeDeviation = 0.0;   ///< over the points reached; NaN if none
    double rmsRelativeDeviation = 0.0;   ///< over the points reached; NaN if none
    int pointsReached = 0;
};

/// Compares a simulated front history (T, Z) with a table at every tabulated 0 < T <= maxT.
FrontComparison compareFront(const std::vector<double>& T, const std::vector<double>& Z,
                             const FrontSample* table, int tableCount, double maxT);

}  // namespace scenes
