// The registry of scenes (see scene_registry.h). Add a scene here to make it known to every tool.
#include "scenes/scene_registry.h"

#include "scenes/dam_break.h"
#include "scenes/pool_at_rest.h"

namespace scenes {

const std::vector<SceneInfo>& sceneList() {
    static const std::vector<SceneInfo> list = {
        {"dam_break", "water column 1 m x 2 m released in a closed 4 m tank; surge front vs Koshizuka & Oka 1996",
         &Scene::make<DamBreak>},
        {"pool_at_rest", "2 m wide tank filled 1 m deep, settling; density error and hydrostatic pressure fit",
         &Scene::make<PoolAtRest>},
    };
    return list;
}

const SceneInfo* findScene(const std::string& name) {
    for (const SceneInfo& info : sceneList()) {
        if (name == info.name) return &info;
    }
    return nullptr;
}

fluid::Result<std::unique_ptr<Scene>> createScene(const std::string& name, const SceneOptions& options) {
    const SceneInfo* info = findScene(name);
    if (!info) return {nullptr, fluid::Status::error("unknown scene '" + name + "'")};
    return info->create(options);
}

}  // namespace scenes
