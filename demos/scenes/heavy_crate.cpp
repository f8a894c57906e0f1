// Scene `heavy_crate` (see heavy_crate.h).
#include "scenes/heavy_crate.h"

#include <box2d/box2d.h>

namespace scenes {

int HeavyCrate::defaultSteps() const { return framesFor(3.0, options().dt); }

fluid::Status HeavyCrate::build() {
    const float spacing = latticeSpacing(kTankWidth * kDepth, particleTarget(), kDepth);
    const fluid::Aabb tank{{0.0f, 0.0f}, {kTankWidth, kTankHeight}};
    fluid::Status status = createTankWorld(spacing, tank, kWallThickness);
    if (!status) return status;
    fluid::Result<fluid::MaterialId> water = fillWater({{0.0f, 0.0f}, {kTankWidth, kDepth}});
    if (!water) return water.status;
    const fluid::MaterialDef& waterDef = world().material(water.value);

    b2BodyDef bodyDef;
    bodyDef.type = b2_dynamicBody;
    bodyDef.position.Set(0.5f * kTankWidth, kDepth + kDropHeight + 0.5f * kCrateHeight);
    crate_ = box2d().CreateBody(&bodyDef);
    b2PolygonShape box;
    box.SetAsBox(0.5f * kCrateWidth, 0.5f * kCrateHeight);
    crate_->CreateFixture(&box, kDensityRatio * waterDef.density);

    setBounds({tank, false});
    return fluid::Status::ok();
}

bool HeavyCrate::onFloor() const {
    const b2PolygonShape* shape = static_cast<const b2PolygonShape*>(crate_->GetFixtureList()->GetShape());
    float lowest = crate_->GetWorldPoint(shape->m_vertices[0]).y;
    for (int k = 1; k < shape->m_count; ++k) lowest = std::min(lowest, crate_->GetWorldPoint(shape->m_vertices[k]).y);
    return lowest - bounds().tank.lower.y <= 2.0f * world().spacing() + b2_polygonRadius + b2_linearSlop;
}

void HeavyCrate::writeMetrics(JsonWriter& json) const {
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("crate_y").number(crate_->GetPosition().y);
    json.key("on_floor").boolean(onFloor());
    json.endObject();
}

}  // namespace scenes
