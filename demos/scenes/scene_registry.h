// The registry of scenes: every scene fluid-demo, the tests and the benchmarks can create by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenes/scene.h"

namespace scenes {

/// One registered scene.
struct SceneInfo {
    const char* name;
    const char* description;  ///< one line
    fluid::Result<std::unique_ptr<Scene>> (*create)(const SceneOptions& options);
};

/// Every scene, in the order fluid-demo --list prints them.
const std::vector<SceneInfo>& sceneList();

/// Every scene as "  name - description" lines, for a --help text.
std::string sceneListText();

/// The scene of that name, or null.
const SceneInfo* findScene(const std::string& name);

/// Creates a scene by name; fails on an unknown name or on options the scene or the library rejects.
fluid::Result<std::unique_ptr<Scene>> createScene(const std::string& name, const SceneOptions& options);

}  // namespace scenes
