// Scene flags shared by the executables (see scene_flags.h).
#include "scene_flags.h"

#include <climits>

#include <fluid/presets.h>

#include "parse_number.h"
#include "pressure_method_name.h"

namespace scenes {

bool sceneFlagTakesValue(const std::string& flag) {
    return flag == "--particles" || flag == "--threads" || flag == "--substeps" || flag == "--dt" ||
           flag == "--crates" || flag == "--stiffness-scale" || flag == "--preset" || flag == "--projection" ||
           flag == "--pressure" || flag == "--iterations" || flag == "--cohesion" || flag == "--near-ratio";
}

bool isSceneSwitch(const std::string& flag) { return flag == "--no-springs"; }

SceneFlag parseSceneFlag(const std::string& flag, const std::string& value, SceneOptions& s, std::string& error) {
    auto invalid = [&](const std::string& rule) {
        error = flag + " must be " + rule + " (got " + value + ")";
        return SceneFlag::invalid;
    };
    if (flag == "--no-springs") {
        s.noSprings = true;
    } else if (flag == "--particles") {
        if (!parseInt(value, 1, INT_MAX, s.particles)) return invalid("an integer > 0");
    } else if (flag == "--threads") {
        if (!parseInt(value, 1, 256, s.threads)) return invalid("an integer from 1 to 256");
    } else if (flag == "--substeps") {
        if (!parseInt(value, 0, INT_MAX, s.substeps)) return invalid("an integer >= 0, 0 = adaptive");
    } else if (flag == "--dt") {
        if (!parsePositive(value, s.dt)) return invalid("a positive number of seconds");
    } else if (flag == "--crates") {
        if (!parseInt(value, 0, INT_MAX, s.crates)) return invalid("an integer >= 0");
    } else if (flag == "--stiffness-scale") {
        if (!parsePositive(value, s.stiffnessScale)) return invalid("a positive number");
    } else if (flag == "--preset") {
        fluid::SolverPreset preset;
        if (!fluid::presetFromName(value.c_str(), preset)) return invalid("fast, balanced or accurate");
        s.preset = value;
    } else if (flag == "--projection") {
        if (value != "on" && value != "off") return invalid("on or off");
        s.projection = value == "on" ? 1 : 0;
    } else if (flag == "--pressure") {
        fluid::PressureMethod method;
        if (!pressureMethodFromName(value.c_str(), method)) return invalid("doubleDensity or positionBased");
        s.pressureMethod = method;
    } else if (flag == "--iterations") {
        if (!parseInt(value, 1, INT_MAX, s.iterations)) return invalid("an integer >= 1");
    } else if (flag == "--cohesion") {
        if (!parseInRange(value, 0.0, 1.0, s.waterCohesion)) return invalid("a number from 0 to 1");
    } else if (flag == "--near-ratio") {
        if (!parseInRange(value, 0.0, 10.0, s.waterNearRatio)) return invalid("a number from 0 to 10");
    } else {
        return SceneFlag::notOurs;
    }
    return SceneFlag::parsed;
}

bool readFlag(int argc, char** argv, int& i, bool (*takesValue)(const std::string&),
              bool (*isSwitch)(const std::string&), std::string& flag, std::string& value, std::string& error) {
    flag = argv[i] ? argv[i] : "";
    value.clear();
    bool hasInlineValue = false;
    const std::size_t equals = flag.find('=');
    if (flag.rfind("--", 0) == 0 && equals != std::string::npos) {
        value = flag.substr(equals + 1);
        flag = flag.substr(0, equals);
        hasInlineValue = true;
    }
    const bool withValue = sceneFlagTakesValue(flag) || takesValue(flag);
    const bool asSwitch = isSceneSwitch(flag) || isSwitch(flag);
    if (!withValue && !asSwitch) {
        error = "unknown flag " + flag + " (see --help)";
        return false;
    }
    if (asSwitch && hasInlineValue) {
        error = flag + " takes no value";
        return false;
    }
    if (withValue && !hasInlineValue) {
        if (i + 1 >= argc || !argv[i + 1]) {
            error = flag + " needs a value (see --help)";
            return false;
        }
        value = argv[++i];
    }
    return true;
}

std::string sceneFlagsHelp() {
    return "  --particles N     about N particles, N > 0; the scene scales its spacing (default: the scene's;\n"
           "                    water_wheel, fed by a nozzle, takes N as a cap hint: spacing 0.02 sqrt(6000/N) m)\n"
           "  --threads T       threads of the fluid step, 1 <= T <= 256 (default 1); results do not depend on T\n"
           "  --substeps K      substeps per frame, K >= 0; 0 = the solver's adaptive choice (default 0)\n"
           "  --dt S            frame length in seconds, S > 0 (default 1/60)\n"
           "  --crates N        crates in floating_crates, N >= 0 (default 6; other scenes ignore it)\n"
           "  --stiffness-scale X  factor X > 0 on the solver's automatic stiffness (default 1)\n"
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
           "                    measure what springs cost\n";
}

}  // namespace scenes
