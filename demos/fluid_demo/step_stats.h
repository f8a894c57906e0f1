// Per-step timing and substep counts of a run, and the figures fluid-demo reports from them.
#pragma once

#include <vector>

namespace fluid_demo {

class StepStats {
public:
    /// Records one World::step: its wall time [ms] and the substeps it took.
    void add(double milliseconds, int substeps);

    int steps() const { return static_cast<int>(milliseconds_.size()); }
    /// Steps left out of the timing as warm-up: the first 10%.
    int warmupSteps() const { return steps() / 10; }
    /// Median wall time of one step over the steps after warm-up [ms]; NaN without steps.
    double medianMilliseconds() const;
    /// Mean wall time of the last `count` steps [ms] (for the progress line).
    double recentMeanMilliseconds(int count) const;
    /// Substeps of the last step (0 without steps), largest, and mean over the steps after warm-up.
    int lastSubsteps() const { return substeps_.empty() ? 0 : substeps_.back(); }
    int maxSubsteps() const;
    double meanSubsteps() const;

private:
    std::vector<double> milliseconds_;
    std::vector<int> substeps_;
};

}  // namespace fluid_demo
