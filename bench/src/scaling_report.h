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

/// Cost per substep at the largest size over that at the size closest to a tenth of it, per scene
/// and mode; NaN when either is missing.
double substepCostRatio(const std::vector<ScalingPoint>& points, const std::string& scene, int fixedSubsteps,
                        int large, int small);

}  // namespace bench
