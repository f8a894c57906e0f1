// Per-step timing and substep counts of a run (see step_stats.h).
#include "step_stats.h"

#include <algorithm>
#include <limits>

namespace fluid_demo {

void StepStats::add(double milliseconds, int substeps) {
    milliseconds_.push_back(milliseconds);
    substeps_.push_back(substeps);
}

double StepStats::medianMilliseconds() const {
    if (milliseconds_.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::vector<double> timed(milliseconds_.begin() + warmupSteps(), milliseconds_.end());
    const std::size_t middle = timed.size() / 2;
    std::nth_element(timed.begin(), timed.begin() + middle, timed.end());
    const double upper = timed[middle];
    if (timed.size() % 2 == 1) return upper;
    const double lower = *std::max_element(timed.begin(), timed.begin() + middle);
    return 0.5 * (lower + upper);
}

double StepStats::recentMeanMilliseconds(int count) const {
    const int n = std::min(count, steps());
    if (n <= 0) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0.0;
    for (int i = steps() - n; i < steps(); ++i) sum += milliseconds_[i];
    return sum / n;
}

int StepStats::maxSubsteps() const {
    return substeps_.empty() ? 0 : *std::max_element(substeps_.begin(), substeps_.end());
}

double StepStats::meanSubsteps() const {
    if (substeps_.empty()) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0.0;
    for (int i = warmupSteps(); i < steps(); ++i) sum += substeps_[i];
    return sum / (steps() - warmupSteps());
}

}  // namespace fluid_demo
