// The registry of scenes (see scene_registry.h). Add a scene here to make it known to every tool.
#include "scenes/scene_registry.h"

#include "scenes/dam_break.h"
#include "scenes/dough_press.h"
#include "scenes/floating_crates.h"
#include "scenes/goo_pour.h"
#include "scenes/heavy_crate.h"
#include "scenes/jelly_squeeze.h"
#include "scenes/projectile.h"
#include "scenes/soak_tank.h"
#include "scenes/spawn_overlap.h"
#include "scenes/jelly_drop.h"
#include "scenes/pool_at_rest.h"
#include "scenes/stirred_pool.h"
#include "scenes/water_wheel.h"
#include "scenes/zero_gravity.h"

namespace scenes {

const std::vector<SceneInfo>& sceneList() {
    static const std::vector<SceneInfo> list = {
        {"dam_break", "water column 1 m x 2 m released in a closed 4 m tank; surge front vs Koshizuka & Oka 1996",
         &Scene::make<DamBreak>},
        {"pool_at_rest", "2 m wide tank filled 1 m deep, settling; density error and hydrostatic pressure fit",
         &Scene::make<PoolAtRest>},
        {"floating_crates",
         "wide crates of density ratio 0.3-2 dropped into a tank 1 m deep (--crates N); Archimedes per crate",
         &Scene::make<FloatingCrates>},
        {"water_wheel", "paddle wheel on a revolute joint turned by a falling stream; its angular velocity",
         &Scene::make<WaterWheel>},
        {"stirred_pool", "kinematic paddle stirring a pool over a chain-shape floor; particles inside bodies",
         &Scene::make<StirredPool>},
        {"jelly_drop",
         "elastic jelly blocks of stiffness 1000, 3000, 10000 1/s^2 dropped onto a wedge, a circle and a box; "
         "shape recovery error per block",
         &Scene::make<JellyDrop>},
        {"dough_press",
         "kinematic presses dent a plastic dough block and an elastic control block, then lift; retained dent",
         &Scene::make<DoughPress>},
        {"goo_pour", "viscoelastic goo poured from a nozzle onto a 30 degree slope; spring count over time",
         &Scene::make<GooPour>},
        {"heavy_crate", "stress: a crate 1000x denser than the water dropped into a pool; it must reach the floor",
         &Scene::make<HeavyCrate>},
        {"projectile", "stress: a dense ball fired at 40 m/s into a pool; no particle tunnels through it",
         &Scene::make<Projectile>},
        {"jelly_squeeze", "stress: an elastic jelly block squashed between a static pedestal and a heavy lid",
         &Scene::make<JellySqueeze>},
        {"spawn_overlap", "stress: a 100 x 100 particle block spawned over a dynamic box",
         &Scene::make<SpawnOverlap>},
        {"soak_tank", "long-run scene: a stirred pool with a floating and a sinking crate and a jelly block",
         &Scene::make<SoakTank>},
        {"zero_gravity", "two water discs colliding in open space without gravity; drift of the total momentum",
         &Scene::make<ZeroGravity>},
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

std::string sceneListText() {
    std::string text;
    for (const SceneInfo& info : sceneList()) {
        text += "  ";
        text += info.name;
        text += " - ";
        text += info.description;
        text += '\n';
    }
    return text;
}

}  // namespace scenes
