// Scene `soak_tank` (see soak_tank.h).
#include "scenes/soak_tank.h"

#include <cmath>

#include <box2d/box2d.h>
#include <fluid/object_def.h>

#include "scenes/body_queries.h"

namespace scenes {

int SoakTank::defaultSteps() const { return framesFor(10.0, options().dt); }

fluid::Status SoakTank::build() {
    // The water takes most particles; the jelly block's share follows from the same spacing.
    const float area = kTankWidth * kDepth + kJellySize * kJellySize;
    const float spacing = latticeSpacing(area, particleTarget(), kDepth);
    const fluid::Aabb tank{{0.0f, 0.0f}, {kTankWidth, kTankHeight}};
    fluid::Status status = createTankWorld(spacing, tank, kWallThickness);
    if (!status) return status;
    const fluid::MaterialDef waterDef = waterIgnoringTank();
    fluid::Result<fluid::MaterialId> water = world().createMaterial(waterDef);
    if (!water) return water.status;
    fluid::Result<fluid::MaterialId> jelly = world().createMaterial(waterDef);
    if (!jelly) return jelly.status;

    // Paddle first; the water fills around it on lattice lines.
    b2BodyDef paddleDef;
    paddleDef.type = b2_kinematicBody;
    paddleDef.position.Set(kPaddleX, 0.45f);
    paddle_ = box2d().CreateBody(&paddleDef);
    b2PolygonShape paddleBox;
    paddleBox.SetAsBox(0.04f, 0.25f);
    paddle_->CreateFixture(&paddleBox, 0.0f);
    fluid::FillDef fill;
    fill.material = water.value;
    const double s = spacing;
    const float gapLow = float(s * std::floor((kPaddleX - 0.04f) / s));
    const float gapHigh = float(s * std::ceil((kPaddleX + 0.04f) / s));
    const float below = float(s * std::floor(0.2f / s));
    for (const fluid::Aabb& box : {fluid::Aabb{{0.0f, 0.0f}, {gapLow, kDepth}},
                                   fluid::Aabb{{gapHigh, 0.0f}, {kTankWidth, kDepth}},
                                   fluid::Aabb{{gapLow, 0.0f}, {gapHigh, below}}}) {
        fluid::Result<int> filled = world().fillBox(box, fill);
        if (!filled) return filled.status;
    }

    fluid::ObjectDef object;
    object.kind = fluid::ObjectKind::elastic;
    object.material = jelly.value;
    object.color = 0xff40d060u;
    const float jx = 0.6f, jy = kDepth + 0.3f;
    fluid::Result<fluid::ObjectId> block = world().createObjectBox(
        {{jx - 0.5f * kJellySize, jy}, {jx + 0.5f * kJellySize, jy + kJellySize}}, object);
    if (!block) return block.status;

    const float ratios[2] = {0.5f, 2.0f};
    const float xs[2] = {1.3f, 1.8f};
    for (int k = 0; k < 2; ++k) {
        b2BodyDef crateDef;
        crateDef.type = b2_dynamicBody;
        crateDef.position.Set(xs[k], kDepth + 0.2f);
        b2Body* crate = box2d().CreateBody(&crateDef);
        b2PolygonShape box;
        box.SetAsBox(0.5f * kCrateWidth, 0.5f * kCrateHeight);
        crate->CreateFixture(&box, ratios[k] * waterDef.density);
    }
    setBounds({tank, false});
    return fluid::Status::ok();
}

void SoakTank::beforeStep() {
    const double t = (double(stepsTaken()) + 0.5) * double(options().dt);
    paddle_->SetLinearVelocity(b2Vec2(float(kPaddleSpeed * std::cos(2.0 * b2_pi * t / kPaddlePeriod)), 0.0f));
}

void SoakTank::writeMetrics(JsonWriter& json) const {
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("paddle_x").number(paddle_->GetPosition().x);
    json.key("springs").integer(world().springCount());
    json.endObject();
}

}  // namespace scenes
