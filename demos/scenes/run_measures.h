// The measures every scene takes the same way after every step: the most escaped particles, the fastest
// particle, whether the state stayed finite, and the density error over the last simulated second.
#pragma once

#include <fluid/world.h>

#include "scenes/density_error.h"
#include "scenes/scene_bounds.h"

namespace scenes {

/// Number of frames of length dt that make up `seconds` (a float dt such as 1/60 counts 60 per second).
int framesFor(double seconds, float dt);

class RunMeasures {
public:
    /// Starts a run of plannedSteps frames of length dt; the density error is sampled from the frame that
    /// begins the last simulated second on (every frame of it, and of any frames past the plan).
    void begin(int plannedSteps, float dt);

    /// Samples the world after step number `stepsTaken` (1 = after the first step). nearSolid (scenes
    /// with bodies) keeps particles within h of a body out of the density error.
    void sample(const fluid::World& world, const SceneBounds& bounds, int stepsTaken,
                const NearSolidTest& nearSolid = {});

    int maxEscaped() const { return maxEscaped_; }
    int lastEscaped() const { return lastEscaped_; }
    /// Largest particle speed seen after any step [m/s]; NaN once a velocity was not finite.
    double maxSpeed() const { return maxSpeed_; }
    /// True while every position and velocity after every step was finite.
    bool finite() const { return finite_; }
    /// Density error averaged over the frames of the last simulated second.
    DensityErrorSample densityError() const { return density_.average(); }
    /// Frames the density error was averaged over.
    int densityFrames() const { return density_.frames(); }
    int plannedSteps() const { return plannedSteps_; }

private:
    int plannedSteps_ = 0;
    int firstDensityStep_ = 1;
    int maxEscaped_ = 0;
    int lastEscaped_ = 0;
    double maxSpeed_ = 0.0;
    bool finite_ = true;
    DensityErrorWindow density_;
    InteriorSet interior_;  // scratch, reused every frame
};

}  // namespace scenes
