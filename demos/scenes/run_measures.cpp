// The measures every scene takes after every step (see run_measures.h).
#include "scenes/run_measures.h"

#include <algorithm>
#include <cmath>

#include "scenes/state_checks.h"

namespace scenes {

int framesFor(double seconds, float dt) {
    // The small tolerance keeps 1.0 / float(1/60) = 59.99999 from becoming 61 or 60.0000001 from 61.
    return std::max(0, static_cast<int>(std::ceil(seconds / double(dt) - 1e-4)));
}

void RunMeasures::begin(int plannedSteps, float dt) {
    const int window = std::max(1, framesFor(1.0, dt));
    plannedSteps_ = plannedSteps;
    firstDensityStep_ = std::max(1, plannedSteps - window + 1);
    maxEscaped_ = 0;
    lastEscaped_ = 0;
    maxSpeed_ = 0.0;
    finite_ = true;
    density_ = DensityErrorWindow(window);
}

void RunMeasures::sample(const fluid::World& world, const SceneBounds& bounds, int stepsTaken,
                         const NearSolidTest& nearSolid) {
    lastEscaped_ = countEscaped(world, bounds);
    maxEscaped_ = std::max(maxEscaped_, lastEscaped_);
    const double speed = scenes::maxSpeed(world);
    if (std::isnan(speed)) {
        maxSpeed_ = speed;  // once a velocity was not finite, the figure stays NaN (reported as null)
    } else if (!std::isnan(maxSpeed_)) {
        maxSpeed_ = std::max(maxSpeed_, speed);
    }
    if (!allFinite(world)) finite_ = false;
    if (stepsTaken >= firstDensityStep_) {
        classifyInterior(world, bounds, interior_, nearSolid);
        density_.add(measureDensityError(interior_));
    }
}

}  // namespace scenes
