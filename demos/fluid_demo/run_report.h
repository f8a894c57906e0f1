// fluid-demo's report of a finished run: the one-line JSON summary (DESIGN.md's contract) and the
// human-readable lines printed without --json.
#pragma once

#include <string>

#include "command_line.h"
#include "scenes/scene.h"
#include "step_stats.h"

namespace fluid_demo {

/// The JSON summary: scene, particles, ..., metrics. `error` (empty if none) is added as a key when set.
std::string jsonReport(const scenes::Scene& scene, const DemoOptions& options, const StepStats& stats,
                       const std::string& error);

/// A few lines for a person reading the terminal.
std::string textReport(const scenes::Scene& scene, const DemoOptions& options, const StepStats& stats);

}  // namespace fluid_demo
