// fluid-demo's command line (see command_line.h).
#include "command_line.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>

#include <fluid/presets.h>

#include "scenes/parse_number.h"
#include "scenes/pressure_method_name.h"
#include "scenes/scene_registry.h"

namespace fluid_demo {
namespace {

using scenes::parsePositive;

// An integer >= min (up to INT_MAX).
bool parseInt(const std::string& text, long long min, int& out) { return scenes::parseInt(text, min, INT_MAX, out); }

bool isPreset(const std::string& name) {
    fluid::SolverPreset preset;
    return fluid::presetFromName(name.c_str(), preset);
}

}  // namespace

std::string helpText() {
    std::string text =
        "usage: fluid-demo [flags]\n"
        "Runs a registered scene headless and reports what it measured.\n"
        "\n"
        "  --list            print the scene names, one per line, and exit\n"
        "  --scene NAME      scene to run (default dam_break)\n"
        "  --steps N         frames to run, N >= 0 (default: the scene's, long enough to settle)\n"
        "  --dt S            frame length in seconds, S > 0 (default 1/60)\n"
        "  --substeps K      substeps per frame, K >= 0; 0 = the solver's adaptive choice (default 0)\n"
        "  --particles N     about N particles, N > 0; the scene scales its spacing (default: the scene's;\n"
        "                    water_wheel, fed by a nozzle, takes N as a cap hint: spacing 0.02 sqrt(6000/N) m)\n"
        "  --threads T       threads of the fluid step, 1 <= T <= 256 (default 1); results do not depend on T\n"
        "  --crates N        crates in floating_crates, N >= 0 (default 6; other scenes ignore it)\n"
        "  --stiffness-scale X  factor X > 0 on the solver's automatic stiffness (default 1)\n"
        "  --frames DIR      write PNG images DIR/<scene>_00000.png, ... (DIR is created if missing);\n"
        "                    image k shows the state after k * N steps (image 0: the initial state),\n"
        "                    with the outlines of the scene's Box2D fixtures\n"
        "  --every N         with --frames: an image every N steps, N >= 1 (default 1)\n"
        "  --preset NAME     solver preset fast, balanced or accurate (fluid::solverPreset; default: SolverDef's defaults)\n"
        "  --projection on|off  the coarse-grid density projection (SolverDef::coarseProjection;\n"
        "                    default: the preset's or SolverDef's, off)\n"
        "  --pressure NAME   pressure method doubleDensity or positionBased (SolverDef::pressureMethod;\n"
        "                    default: the preset's, else doubleDensity)\n"
        "  --iterations N    relaxation iterations per substep of the pressure method, N >= 1: Gauss-Seidel sweeps\n"
        "                    (SolverDef::relaxationIterations, default 1) or, for positionBased, Jacobi iterations\n"
        "                    (SolverDef::positionBased.iterations, default 4)\n"
        "  --cohesion X      the scenes' water: MaterialDef::cohesion, 0 <= X <= 1 (default 1)\n"
        "  --near-ratio X    the scenes' water: MaterialDef::nearStiffnessRatio, 0 <= X <= 10 (default 0.2);\n"
        "                    --cohesion 0 --near-ratio 0.05 floats bodies by Archimedes (docs/solver.md)\n"
        "  --no-springs      build the scene's spring objects as plain fluid (same particles), to\n"
        "                    measure what springs cost\n"
        "  --json            print one JSON object with the run's figures as the last line on stdout\n"
        "  --help            print this text and exit\n"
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
        std::string flag = argv[i];
        std::string value;
        bool hasInlineValue = false;
        const std::size_t equals = flag.find('=');
        if (flag.rfind("--", 0) == 0 && equals != std::string::npos) {
            value = flag.substr(equals + 1);
            flag = flag.substr(0, equals);
            hasInlineValue = true;
        }
        const bool takesValue = flag == "--scene" || flag == "--steps" || flag == "--dt" ||
                                flag == "--substeps" || flag == "--particles" || flag == "--threads" ||
                                flag == "--crates" || flag == "--stiffness-scale" || flag == "--frames" || flag == "--every" || flag == "--preset" ||
                                flag == "--projection" || flag == "--pressure" || flag == "--iterations" ||
                                flag == "--cohesion" || flag == "--near-ratio";
        const bool isSwitch =
            flag == "--help" || flag == "-h" || flag == "--list" || flag == "--json" || flag == "--no-springs";
        if (!takesValue && !isSwitch) return fail("unknown flag " + flag + " (see --help)");
        if (isSwitch && hasInlineValue) return fail(flag + " takes no value");
        if (takesValue && !hasInlineValue) {
            if (i + 1 >= argc) return fail(flag + " needs a value (see --help)");
            value = argv[++i];
        }

        if (flag == "--help" || flag == "-h") {
            o.help = true;
        } else if (flag == "--list") {
            o.list = true;
        } else if (flag == "--no-springs") {
            o.noSprings = true;
        } else if (flag == "--json") {
            o.json = true;
        } else if (flag == "--scene") {
            if (!scenes::findScene(value)) return fail("--scene: unknown scene '" + value + "' (see --list)");
            o.scene = value;
        } else if (flag == "--steps") {
            if (!parseInt(value, 0, o.steps)) return fail("--steps must be an integer >= 0 (got " + value + ")");
        } else if (flag == "--dt") {
            if (!parsePositive(value, o.dt))
                return fail("--dt must be a positive number of seconds (got " + value + ")");
        } else if (flag == "--substeps") {
            if (!parseInt(value, 0, o.substeps))
                return fail("--substeps must be an integer >= 0, 0 = adaptive (got " + value + ")");
        } else if (flag == "--particles") {
            if (!parseInt(value, 1, o.particles)) return fail("--particles must be an integer > 0 (got " + value + ")");
        } else if (flag == "--threads") {
            if (!parseInt(value, 1, o.threads) || o.threads > 256)
                return fail("--threads must be an integer from 1 to 256 (got " + value + ")");
        } else if (flag == "--crates") {
            if (!parseInt(value, 0, o.crates)) return fail("--crates must be an integer >= 0 (got " + value + ")");
        } else if (flag == "--stiffness-scale") {
            if (!parsePositive(value, o.stiffnessScale))
                return fail("--stiffness-scale must be a positive number (got " + value + ")");
        } else if (flag == "--frames") {
            if (value.empty()) return fail("--frames needs a folder name");
            o.framesDir = value;
        } else if (flag == "--every") {
            if (!parseInt(value, 1, o.every)) return fail("--every must be an integer >= 1 (got " + value + ")");
        } else if (flag == "--preset") {
            if (!isPreset(value)) return fail("--preset must be fast, balanced or accurate (got " + value + ")");
            o.preset = value;
        } else if (flag == "--projection") {
            if (value != "on" && value != "off") return fail("--projection must be on or off (got " + value + ")");
            o.projection = value == "on" ? 1 : 0;
        } else if (flag == "--pressure") {
            fluid::PressureMethod method;
            if (!scenes::pressureMethodFromName(value.c_str(), method))
                return fail("--pressure must be doubleDensity or positionBased (got " + value + ")");
            o.pressure = value;
        } else if (flag == "--iterations") {
            if (!parseInt(value, 1, o.iterations)) return fail("--iterations must be an integer >= 1 (got " + value + ")");
        } else if (flag == "--cohesion") {
            if (!scenes::parseInRange(value, 0.0, 1.0, o.cohesion))
                return fail("--cohesion must be a number from 0 to 1 (got " + value + ")");
        } else if (flag == "--near-ratio") {
            if (!scenes::parseInRange(value, 0.0, 10.0, o.nearRatio))
                return fail("--near-ratio must be a number from 0 to 10 (got " + value + ")");
        }
    }
    return result;
}

}  // namespace fluid_demo
