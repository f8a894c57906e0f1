// fluid-demo's command line: the flags of DESIGN.md's executable contract, parsed and checked.
#pragma once

#include <string>

#include "scenes/scene_options.h"

namespace fluid_demo {

/// Everything the command line can set. -1 / empty = not given (the scene's default).
struct DemoOptions {
    bool help = false;
    bool list = false;
    bool json = false;
    std::string scene = "dam_break";
    int steps = -1;        ///< frames to run; -1 = the scene's default
    scenes::SceneOptions sceneOptions;  ///< the scene flags: --particles, --threads, --dt, ... (scenes/scene_flags.h)
    std::string framesDir; ///< empty = no images
    int every = 1;         ///< write an image every N steps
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
