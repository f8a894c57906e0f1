// The command-line flags that set up a scene, shared by fluid-demo and fluid-viewer so that both take
// the same names, ranges and messages: --particles, --threads, --substeps, --dt, --crates,
// --stiffness-scale, --preset, --projection, --pressure, --iterations, --cohesion, --near-ratio and
// the switch --no-springs. Each executable keeps its own flags and asks here first.
#pragma once

#include <string>

#include "scene_options.h"

namespace scenes {

/// What parseSceneFlag made of a flag.
enum class SceneFlag {
    notOurs,  ///< not a scene flag: the executable's own (or unknown)
    parsed,   ///< stored in the SceneOptions
    invalid,  ///< a scene flag with a bad value; the message says which and why
};

/// True for the scene flags that take a value, false for --no-springs and every other flag.
bool sceneFlagTakesValue(const std::string& flag);
/// True for the scene flags without a value (--no-springs).
bool isSceneSwitch(const std::string& flag);
/// Stores flag's value in options (a switch ignores value); on SceneFlag::invalid, error names the
/// flag, its range and the value given.
SceneFlag parseSceneFlag(const std::string& flag, const std::string& value, SceneOptions& options, std::string& error);
/// The help lines of the scene flags, for --help.
std::string sceneFlagsHelp();

/// Reads the flag at argv[i] as "--flag value" or "--flag=value" into flag and value, moving i past a
/// separate value. A flag is known when it is a scene flag or the executable's own: takesValue(flag)
/// for one with a value, isSwitch(flag) for one without. False, with the message in error, for an
/// unknown flag, a switch given a value, or a missing value.
bool readFlag(int argc, char** argv, int& i, bool (*takesValue)(const std::string&),
              bool (*isSwitch)(const std::string&), std::string& flag, std::string& value, std::string& error);

}  // namespace scenes
