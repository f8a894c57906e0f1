// fluid-viewer's command line: fluid-demo's scene flags (same meaning) plus the window and headless flags.
#pragma once

#include <string>

#include "particle_colors.h"
#include "scenes/scene_options.h"

namespace viewer {

/// Everything the command line can set.
struct ViewerOptions {
    bool help = false;
    bool list = false;
    std::string scene = "dam_break";
    /// particles, dt, substeps and threads as fluid-demo's --particles, --dt, --substeps, --threads.
    scenes::SceneOptions sceneOptions;
    int frames = 0;            ///< frames to run before exiting; 0 = until the window is closed
    std::string screenshot;    ///< where to save the last frame (.png, otherwise BMP); empty = nowhere
    int windowWidth = 960;     ///< [pixels]
    int windowHeight = 640;    ///< [pixels]
    bool software = false;     ///< use SDL's software renderer even when an accelerated one exists
    /// Keys pressed before the first frame, one character each (the keys' own letters, ' ' for space,
    /// '<' and '>' for the left and right arrows), e.g. to test scene switching headless.
    std::string press;
    ColorMode color = ColorMode::speed;
};

/// Outcome of parsing: ok, or the message for stderr (fluid-viewer then exits with status 2).
struct ViewerParseResult {
    ViewerOptions options;
    bool ok = true;
    std::string error;
};

/// Parses argv ("--flag value" or "--flag=value"); rejects unknown flags, missing or non-numeric
/// values, out-of-range numbers and unknown scene names, naming the flag.
ViewerParseResult parseViewerCommandLine(int argc, char** argv);

/// The --help text (flags, keys, mouse, scenes).
std::string viewerHelpText();

}  // namespace viewer
