// Pouring fluid (see fluid_pour.h).
#include "fluid_pour.h"

namespace viewer {

int pourFluid(scenes::Scene& scene, fluid::Vec2 point) {
    fluid::World& world = scene.world();
    if (world.materialCount() == 0) return 0;
    const float s = world.spacing();
    const fluid::Aabb& tank = scene.bounds().tank;
    const float minGap2 = 0.81f * s * s;
    int created = 0;
    for (int row = 0; row < kPourSide; ++row) {
        for (int column = 0; column < kPourSide; ++column) {
            const float offset = 0.5f * float(kPourSide - 1);
            const fluid::Vec2 site = point + s * fluid::Vec2{float(column) - offset, float(row) - offset};
            if (site.x < tank.lower.x + 0.5f * s || site.x > tank.upper.x - 0.5f * s ||
                site.y < tank.lower.y + 0.5f * s || site.y > tank.upper.y - 0.5f * s) {
                continue;
            }
            if (scene.nearBody(site, 0.5f * s)) continue;
            // Brute force over the particles: a few sites per frame, so O(9 N) is cheap next to a step.
            const fluid::Vec2* x = world.positions();
            bool crowded = false;
            for (int i = 0; i < world.particleCount() && !crowded; ++i) {
                const fluid::Vec2 d = x[i] - site;
                crowded = fluid::dot(d, d) < minGap2;
            }
            if (crowded) continue;
            fluid::ParticleDef def;
            def.position = site;
            def.material = 0;
            if (!world.createParticle(def)) return created;
            ++created;
        }
    }
    return created;
}

}  // namespace viewer
