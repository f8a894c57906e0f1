// Tables, CSV, plot and preset choice of `fluid-bench pareto` (see pareto.h).
#pragma once

#include <string>
#include <vector>

#include "machine_info.h"
#include "pareto.h"

namespace bench {

/// Index of the cheapest stable point at the default particle counts whose mean pool density error is
/// at most maxPoolError (infinity: any); -1 when none qualifies. Cheapest by relaxation sweeps per
/// frame in pool_at_rest (substeps x sweeps), which sets the cost and, unlike wall time on a shared
/// machine, is the same on every run (wall time once ranked 83 substeps below 59).
int cheapestStable(const std::vector<ParetoPoint>& points, double maxPoolError);

/// Prints the table and the three presets (fast: cheapest stable; balanced: pool error <= 2%;
/// accurate: <= 0.5%), writes <out>/pareto.csv and <out>/pareto.png.
void reportPareto(const std::vector<ParetoPoint>& points, const std::string& out, const MachineInfo& machine);

}  // namespace bench
