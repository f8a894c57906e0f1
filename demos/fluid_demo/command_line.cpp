// fluid-demo's command line (see command_line.h).
#include "command_line.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>

#include "scenes/parse_number.h"
#include "scenes/scene_flags.h"
#include "scenes/scene_registry.h"

namespace fluid_demo {
namespace {

// An integer >= min (up to INT_MAX).
bool parseInt(const std::string& text, long long min, int& out) { return scenes::parseInt(text, min, INT_MAX, out); }

// fluid-demo's own flags (the scene flags come from scenes/scene_flags.h).
bool takesValue(const std::string& flag) {
    return flag == "--scene" || flag == "--steps" || flag == "--frames" || flag == "--every";
}
bool isSwitch(const std::string& flag) { return flag == "--help" || flag == "-h" || flag == "--list" || flag == "--json"; }

}  // namespace

std::string helpText() {
    std::string text =
        "usage: fluid-demo [flags]\n"
        "Runs a registered scene headless and reports what it measured.\n"
        "\n"
        "  --list            print the scene names, one per line, and exit\n"
        "  --scene NAME      scene to run (default dam_break)\n"
        "  --steps N         frames to run, N >= 0 (default: the scene's, long enough to settle)\n"
        "  --frames DIR      write PNG images DIR/<scene>_00000.png, ... (DIR is created if missing);\n"
        "                    image k shows the state after k * N steps (image 0: the initial state),\n"
        "                    with the outlines of the scene's Box2D fixtures\n"
        "  --every N         with --frames: an image every N steps, N >= 1 (default 1)\n"
        "  --json            print one JSON object with the run's figures as the last line on stdout\n"
        "  --help            print this text and exit\n"
        "scene set-up (the same in fluid-viewer):\n" +
        scenes::sceneFlagsHelp() +
        "\n"
        "Progress goes to stderr. Exit status: 0 ok, 1 the library reported an error or the state became\n"
        "non-finite, 2 bad command line.\n"
        "\n"
        "scenes:\n";
    return text + scenes::sceneListText();
}

ParseResult parseCommandLine(int argc, char** argv) {
    ParseResult result;
    DemoOptions& o = result.options;
    auto fail = [&result](const std::string& message) {
        result.ok = false;
        result.error = message;
        return result;
    };

    for (int i = 1; i < argc; ++i) {
        std::string flag, value, error;
        if (!scenes::readFlag(argc, argv, i, takesValue, isSwitch, flag, value, error)) return fail(error);
        const scenes::SceneFlag sceneFlag = scenes::parseSceneFlag(flag, value, o.sceneOptions, error);
        if (sceneFlag == scenes::SceneFlag::invalid) return fail(error);
        if (sceneFlag == scenes::SceneFlag::parsed) continue;
        if (flag == "--help" || flag == "-h") {
            o.help = true;
        } else if (flag == "--list") {
            o.list = true;
        } else if (flag == "--json") {
            o.json = true;
        } else if (flag == "--scene") {
            if (!scenes::findScene(value)) return fail("--scene: unknown scene '" + value + "' (see --list)");
            o.scene = value;
        } else if (flag == "--steps") {
            if (!parseInt(value, 0, o.steps)) return fail("--steps must be an integer >= 0 (got " + value + ")");
        } else if (flag == "--frames") {
            if (value.empty()) return fail("--frames needs a folder name");
            o.framesDir = value;
        } else if (flag == "--every") {
            if (!parseInt(value, 1, o.every)) return fail("--every must be an integer >= 1 (got " + value + ")");
        }
    }
    return result;
}

}  // namespace fluid_demo
