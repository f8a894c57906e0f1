// Scene `spawn_overlap` (see spawn_overlap.h).
#include "scenes/spawn_overlap.h"

#include <box2d/box2d.h>

#include "scenes/body_queries.h"

namespace scenes {

int SpawnOverlap::defaultSteps() const { return framesFor(2.0, options().dt); }

fluid::Status SpawnOverlap::build() {
    const float spacing = latticeSpacing(kBlockSide * kBlockSide, particleTarget(), kBlockSide);
    const fluid::Aabb tank{{0.0f, 0.0f}, {kTankWidth, kTankHeight}};
    fluid::Status status = createTankWorld(spacing, tank, kWallThickness);
    if (!status) return status;
    const fluid::MaterialDef waterDef = waterIgnoringTank();

    // The box first, then the fluid on top of it: the game spawns into an existing body.
    b2BodyDef bodyDef;
    bodyDef.type = b2_dynamicBody;
    bodyDef.position.Set(0.5f * kTankWidth, kBoxY);
    box_ = box2d().CreateBody(&bodyDef);
    b2PolygonShape box;
    box.SetAsBox(0.5f * kBoxWidth, 0.5f * kBoxHeight);
    box_->CreateFixture(&box, kBoxDensityRatio * waterDef.density);

    const float left = 0.5f * (kTankWidth - kBlockSide);
    fluid::Result<fluid::MaterialId> water =
        fillWater({{left, kBlockBottom}, {left + kBlockSide, kBlockBottom + kBlockSide}});
    if (!water) return water.status;
    spawned_ = world().particleCount();  // the block is the world's only fill

    setBounds({tank, false});
    return fluid::Status::ok();
}

void SpawnOverlap::writeMetrics(JsonWriter& json) const {
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("spawned").integer(spawned_);
    json.key("box_y").number(box_->GetPosition().y);
    json.key("box_speed").number(box_->GetLinearVelocity().Length());
    json.endObject();
}

}  // namespace scenes
