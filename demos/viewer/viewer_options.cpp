// fluid-viewer's command line (see viewer_options.h).
#include "viewer_options.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>

#include "scenes/parse_number.h"
#include "scenes/scene_flags.h"
#include "scenes/scene_registry.h"

namespace viewer {
namespace {

using scenes::parseInt;

// "WxH" with both sides from 64 to 8192 pixels.
bool parseWindowSize(const std::string& text, int& width, int& height) {
    const std::size_t x = text.find('x');
    if (x == std::string::npos) return false;
    return parseInt(text.substr(0, x), 64, 8192, width) && parseInt(text.substr(x + 1), 64, 8192, height);
}

// fluid-viewer's own flags (the scene flags come from scenes/scene_flags.h).
bool takesValue(const std::string& flag) {
    return flag == "--scene" || flag == "--color" || flag == "--window" || flag == "--frames" ||
           flag == "--screenshot" || flag == "--press";
}
bool isSwitch(const std::string& flag) {
    return flag == "--help" || flag == "-h" || flag == "--list" || flag == "--software";
}

}  // namespace

std::string viewerHelpText() {
    std::string text =
        "usage: fluid-viewer [flags]\n"
        "Shows a registered scene in a window: particles, springs, Box2D fixtures and the tank.\n"
        "\n"
        "  --list            print the scene names, one per line, and exit\n"
        "  --scene NAME      scene to open (default dam_break)\n"
        "  --color MODE      particle colours: speed, density or material (default speed)\n"
        "  --window WxH      window size in pixels, 64..8192 each (default 960x640)\n"
        "  --frames N        run N >= 1 frames, then exit (default: until closed)\n"
        "  --screenshot PATH save the last frame: PNG if PATH ends in .png, otherwise BMP\n"
        "  --software        use SDL's software renderer (also the fallback when no accelerated one works)\n"
        "  --press KEYS      press these keys before the first frame: space n r t c q, < and > for the\n"
        "                    arrows (e.g. --press '>>t': two scenes on, then two threads)\n"
        "  --help            print this text and exit\n"
        "scene set-up, as in fluid-demo:\n" +
        scenes::sceneFlagsHelp() +
        "\n"
        "keys: space pause/resume, n one step while paused, r reset, left/right or tab/shift-tab\n"
        "previous/next scene, t threads 1 <-> 2, c colour mode, escape or q quit.\n"
        "mouse: left button drags a dynamic body, right button pours water (material 0).\n"
        "Exit status: 0 ok, 1 SDL or the scene failed, 2 bad command line.\n"
        "\n"
        "scenes:\n";
    return text + scenes::sceneListText();
}

ViewerParseResult parseViewerCommandLine(int argc, char** argv) {
    ViewerParseResult result;
    ViewerOptions& o = result.options;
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
        } else if (flag == "--software") {
            o.software = true;
        } else if (flag == "--scene") {
            if (!scenes::findScene(value)) return fail("--scene: unknown scene '" + value + "' (see --list)");
            o.scene = value;
        } else if (flag == "--color") {
            if (!colorModeFromName(value.c_str(), o.color))
                return fail("--color must be speed, density or material (got " + value + ")");
        } else if (flag == "--window") {
            if (!parseWindowSize(value, o.windowWidth, o.windowHeight))
                return fail("--window must be WxH with W and H integers from 64 to 8192 (got " + value + ")");
        } else if (flag == "--frames") {
            if (!parseInt(value, 1, INT_MAX, o.frames)) return fail("--frames must be an integer >= 1 (got " + value + ")");
        } else if (flag == "--press") {
            if (value.find_first_not_of(" nrtcq<>") != std::string::npos)
                return fail("--press takes the keys space, n, r, t, c, q, < and > (got " + value + ")");
            o.press = value;
        } else if (flag == "--screenshot") {
            if (value.empty()) return fail("--screenshot needs a file name");
            o.screenshot = value;
        }
    }
    return result;
}

}  // namespace viewer
