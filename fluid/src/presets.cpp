// The solver presets (see presets.h). The numbers are the sweep points `fluid-bench pareto` picks; that
// command prints whether they still match its choice.
#include "fluid/presets.h"

#include <cstring>
#include <initializer_list>

namespace fluid {

SolverDef solverPreset(SolverPreset preset) {
    SolverDef d;
    switch (preset) {
        case SolverPreset::fast:
            d.targetDensityError = 0.02f;
            d.relaxationIterations = 1;
            d.maxSubsteps = 16;
            break;
        case SolverPreset::balanced:
            d.targetDensityError = 0.02f;
            d.relaxationIterations = 1;
            d.maxSubsteps = 48;
            break;
        case SolverPreset::accurate:
            d.targetDensityError = 0.005f;
            d.relaxationIterations = 1;
            d.maxSubsteps = 96;
            break;
    }
    return d;
}

const char* presetName(SolverPreset preset) {
    switch (preset) {
        case SolverPreset::fast: return "fast";
        case SolverPreset::balanced: return "balanced";
        case SolverPreset::accurate: return "accurate";
    }
    return "unknown";
}

bool presetFromName(const char* name, SolverPreset& out) {
    if (!name) return false;
    for (SolverPreset p : {SolverPreset::fast, SolverPreset::balanced, SolverPreset::accurate}) {
        if (std::strcmp(name, presetName(p)) == 0) {
            out = p;
            return true;
        }
    }
    return false;
}

}  // namespace fluid
