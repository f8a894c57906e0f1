// Solver presets: three SolverDefs picked from the measured trade-off between run time and error
// (`fluid-bench pareto`, README "Performance and accuracy"). Start from one and adjust:
//
//   fluid::WorldDef def;
//   def.solver = fluid::solverPreset(fluid::SolverPreset::balanced);
//
// Measured on a 2-core AMD EPYC, one thread, 1/60 s frames (bench/results/pareto.csv):
// "Cheapest" counts relaxation sweeps per frame (substeps x sweeps) in pool_at_rest at 20k particles.
//   fast      the cheapest sweep point that stayed stable in every scene with no particle escaping or
//             inside a body: pool_at_rest (20k particles) compresses 4.7%, 16 substeps per frame.
//   balanced  the cheapest point with pool_at_rest's mean density error at most 2%: 1.5%, about 30
//             substeps per frame at 20k particles (the default SolverDef compresses it 0.77%).
//   accurate  the cheapest point at most 0.5%: 0.39% with up to 96 substeps (58 per frame at 20k).
#pragma once

#include "fluid/world_def.h"

namespace fluid {

/// The three measured presets; see the file comment for what each costs and how accurate it is.
enum class SolverPreset { fast, balanced, accurate };

/// The preset's solver settings (every field not named keeps SolverDef's default).
SolverDef solverPreset(SolverPreset preset);

/// "fast", "balanced" or "accurate".
const char* presetName(SolverPreset preset);

/// Looks a preset up by name; false (out unchanged) for any other name.
bool presetFromName(const char* name, SolverPreset& out);

}  // namespace fluid
