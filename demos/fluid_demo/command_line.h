// fluid-demo's command line: the flags of DESIGN.md's executable contract, parsed and checked.
#pragma once

#include <string>

namespace fluid_demo {

/// Everything the command line can set. -1 / empty = not given (the scene's default).
struct DemoOptions {
    bool help = false;
    bool list = false;
    bool json = false;
    std::string scene = "dam_break";
    int steps = -1;        ///< frames to run; -1 = the scene's default
    float dt = 1.0f / 60.0f;
    int substeps = 0;      ///< 0 = adaptive
    int particles = 0;     ///< 0 = the scene's default
    int threads = 1;
    int crates = -1;       ///< crates of scenes with crates; -1 = the scene's default
    float stiffnessScale = 1.0f;  ///< factor on the solver's automatic stiffness
    bool noSprings = false;  ///< --no-springs: spring objects become plain fluid
    int projection = -1;     ///< --projection: 1 on, 0 off, -1 the solver's choice
    std::string framesDir; ///< empty = no images
    int every = 1;         ///< write an image every N steps
    std::string preset;    ///< "fast", "balanced" or "accurate" (fluid::solverPreset); empty = SolverDef defaults
    std::string pressure;  ///< --pressure: a PressureMethod's name; empty = the preset's (or SolverDef's) method
    int iterations = 0;    ///< --iterations: relaxation iterations per substep of the method; 0 = the solver's
    float cohesion = -1.0f;   ///< --cohesion: the water's MaterialDef::cohesion; -1 = the scene's
    float nearRatio = -1.0f;  ///< --near-ratio: the water's MaterialDef::nearStiffnessRatio; -1 = the scene's
};

/// Outcome of parsing: ok, or the message for stderr (fluid-demo then exits with status 2).
struct ParseResult {
    DemoOptions options;
    bool ok = true;
    std::string error;
};

/// Parses argv (flags as "--flag value" or "--flag=value"). Rejects unknown flags, missing and
/// non-numeric values, out-of-range numbers and unknown scene, preset or pressure method names, naming the flag.
ParseResult parseCommandLine(int argc, char** argv);

/// The --help text.
std::string helpText();

}  // namespace fluid_demo
