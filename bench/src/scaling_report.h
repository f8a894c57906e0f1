// Tables, CSV and plot of `fluid-bench scaling` (see scaling.h).
#pragma once

#include <string>
#include <vector>

#include "machine_info.h"
#include "scaling.h"

namespace bench {

/// Prints the table and the 100k/10k cost ratios per substep, writes <out>/scaling.csv and
/// <out>/scaling.png.
void reportScaling(const std::vector<ScalingPoint>& points, const std::string& out, const MachineInfo& machine);

/// Cost per substep at `large` requested particles over that at `small`, for one scene, substep mode
/// and thread count; NaN when either is missing.
double substepCostRatio(const std::vector<ScalingPoint>& points, const std::string& scene, int fixedSubsteps,
                        int large, int small, int threads);

}  // namespace bench
