// Embedding the fluid in a Box2D game: a crate dropped into a tank of water. The README quotes this.
#include <cstdio>

#include <box2d/box2d.h>

#include "coupling/coupled_world.h"

int main() {
    b2World world(b2Vec2(0.0f, -9.81f));                  // the game's world, as before
    b2BodyDef crateDef;
    crateDef.type = b2_dynamicBody;
    crateDef.position.Set(1.0f, 1.2f);
    b2Body* crate = world.CreateBody(&crateDef);
    b2PolygonShape box;
    box.SetAsBox(0.2f, 0.08f);
    crate->CreateFixture(&box, 500.0f);                   // kg/m^2: half as dense as the water

    fluid::WorldDef water;
    water.particleSpacing = 0.03f;                        // m
    water.container.enabled = true;                       // the tank holds the water
    water.container.box = {{0.0f, 0.0f}, {2.0f, 2.0f}};
    auto coupled = coupling::CoupledWorld::create(&world, water);
    if (!coupled) return std::printf("%s\n", coupled.status.message().c_str()), 1;
    fluid::World& fluid = coupled.value->fluid();
    fluid::FillDef fill;
    fill.material = fluid.createMaterial(fluid::MaterialDef{}).value;
    fluid.fillBox({{0.0f, 0.0f}, {2.0f, 0.8f}}, fill);

    for (int frame = 0; frame < 120; ++frame) {           // the game loop: step both worlds
        fluid::Status s = coupled.value->step(1.0f / 60.0f);
        if (!s) return std::printf("%s\n", s.message().c_str()), 1;
    }
    std::printf("%d particles; crate at y = %.2f m\n", fluid.particleCount(), crate->GetPosition().y);
    return crate->GetPosition().y > 0.6f ? 0 : 1;         // it floats (the water's top is near 0.8 m)
}
