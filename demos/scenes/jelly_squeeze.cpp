// Scene `jelly_squeeze` (see jelly_squeeze.h).
#include "scenes/jelly_squeeze.h"

#include <box2d/box2d.h>
#include <fluid/object_def.h>

#include "scenes/body_queries.h"

namespace scenes {

int JellySqueeze::defaultSteps() const { return framesFor(3.0, options().dt); }

fluid::Status JellySqueeze::build() {
    const float spacing = latticeSpacing(kJellyWidth * kJellyHeight, particleTarget(), kJellyHeight);
    const fluid::Aabb tank{{0.0f, 0.0f}, {kTankWidth, kTankHeight}};
    fluid::Status status = createTankWorld(spacing, tank, kWallThickness);
    if (!status) return status;
    const fluid::MaterialDef jellyDef = waterIgnoringTank();
    fluid::Result<fluid::MaterialId> jelly = world().createMaterial(jellyDef);
    if (!jelly) return jelly.status;

    // Pedestal and lid are in the default category: the jelly collides with both.
    const float x = 0.5f * kTankWidth;
    b2BodyDef pedestalDef;
    pedestalDef.position.Set(x, 0.5f * kPedestalHeight);
    b2Body* pedestal = box2d().CreateBody(&pedestalDef);
    b2PolygonShape pedestalBox;
    pedestalBox.SetAsBox(0.5f * kPedestalWidth, 0.5f * kPedestalHeight);
    pedestal->CreateFixture(&pedestalBox, 0.0f);

    const fluid::Aabb block{{x - 0.5f * kJellyWidth, kPedestalHeight},
                            {x + 0.5f * kJellyWidth, kPedestalHeight + kJellyHeight}};
    if (options().noSprings) {
        fluid::FillDef fill;
        fill.material = jelly.value;
        fluid::Result<int> filled = world().fillBox(block, fill);
        if (!filled) return filled.status;
    } else {
        fluid::ObjectDef object;
        object.kind = fluid::ObjectKind::elastic;
        object.material = jelly.value;
        fluid::Result<fluid::ObjectId> created = world().createObjectBox(block, object);
        if (!created) return created.status;
    }

    b2BodyDef lidDef;
    lidDef.type = b2_dynamicBody;
    lidDef.position.Set(x, block.upper.y + kLidGap + 0.5f * kLidHeight);
    lid_ = box2d().CreateBody(&lidDef);
    b2PolygonShape lidBox;
    lidBox.SetAsBox(0.5f * kLidWidth, 0.5f * kLidHeight);
    lid_->CreateFixture(&lidBox, kLidDensityRatio * jellyDef.density);
    // A vertical slider on the pedestal keeps the lid level and over the block: on its own a heavy lid
    // on a springy block tips over and slides off instead of squeezing it.
    b2PrismaticJointDef slider;
    slider.Initialize(pedestal, lid_, lid_->GetPosition(), b2Vec2(0.0f, 1.0f));
    box2d().CreateJoint(&slider);

    setBounds({tank, false});
    return fluid::Status::ok();
}

void JellySqueeze::writeMetrics(JsonWriter& json) const {
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("lid_y").number(lid_->GetPosition().y);
    json.key("lid_gap").number(lid_->GetPosition().y - 0.5f * kLidHeight - kPedestalHeight);
    json.key("springs").integer(world().springCount());
    json.endObject();
}

}  // namespace scenes
