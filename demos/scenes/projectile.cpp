// Scene `projectile` (see projectile.h).
#include "scenes/projectile.h"

#include <cmath>

#include <box2d/box2d.h>

namespace scenes {

int Projectile::defaultSteps() const { return framesFor(2.0, options().dt); }

fluid::Status Projectile::build() {
    const float spacing = latticeSpacing(kTankWidth * kDepth, particleTarget(), kDepth);
    const fluid::Aabb tank{{0.0f, 0.0f}, {kTankWidth, kTankHeight}};
    fluid::Status status = createTankWorld(spacing, tank, kWallThickness);
    if (!status) return status;
    fluid::Result<fluid::MaterialId> water = fillWater({{0.0f, 0.0f}, {kTankWidth, kDepth}});
    if (!water) return water.status;
    const fluid::MaterialDef& waterDef = world().material(water.value);

    // A bullet, so that Box2D's continuous collision keeps it out of the tank's walls too.
    b2BodyDef bodyDef;
    bodyDef.type = b2_dynamicBody;
    bodyDef.bullet = true;
    bodyDef.position.Set(kStartX, kStartY);
    const float angle = -b2_pi / 6.0f;
    bodyDef.linearVelocity.Set(kSpeed * std::cos(angle), kSpeed * std::sin(angle));
    ball_ = box2d().CreateBody(&bodyDef);
    b2CircleShape circle;
    circle.m_radius = kRadius;
    ball_->CreateFixture(&circle, kDensityRatio * waterDef.density);

    setBounds({tank, false});
    return fluid::Status::ok();
}

void Projectile::writeMetrics(JsonWriter& json) const {
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("ball_x").number(ball_->GetPosition().x);
    json.key("ball_y").number(ball_->GetPosition().y);
    json.key("ball_speed").number(ball_->GetLinearVelocity().Length());
    json.endObject();
}

}  // namespace scenes
