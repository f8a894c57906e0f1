// Scene `goo_pour` (see goo_pour.h): a tank with a fluid container and a static Box2D floor and walls
// on the same faces, a triangular static slope under a nozzle of viscoelastic goo.
#include "scenes/goo_pour.h"

#include <algorithm>
#include <cmath>

#include <box2d/box2d.h>

#include "scenes/body_queries.h"

namespace scenes {

int GooPour::defaultSteps() const { return framesFor(5.0, options().dt); }

fluid::Status GooPour::build() {
    const float spacing = kDefaultSpacing * std::sqrt(float(defaultParticles()) / float(particleTarget()));
    const fluid::Aabb tank{{0.0f, 0.0f}, {kTankWidth, kTankHeight}};
    fluid::Status status = createTankWorld(spacing, tank, kWallThickness);
    if (!status) return status;

    fluid::MaterialDef gooDef = waterIgnoringTank();
    gooDef.springStiffness = kSpringStiffness;
    gooDef.yieldRatio = kYieldRatio;
    gooDef.plasticity = kPlasticity;
    gooDef.viscositySigma = kViscositySigma;
    gooDef.viscosityBeta = kViscosityBeta;
    gooDef.color = 0xff60d040u;
    fluid::Result<fluid::MaterialId> goo = world().createMaterial(gooDef);
    if (!goo) return goo.status;
    fluid::NozzleDef nozzle;
    nozzle.position = {kNozzleX, kNozzleY};
    nozzle.velocity = {0.0f, -kNozzleSpeed};
    nozzle.width = kNozzleWidth;
    nozzle.material = goo.value;
    fluid::Result<fluid::NozzleId> created = world().createNozzle(nozzle);
    if (!created) return created.status;


    // The slope: a right triangle on the floor whose hypotenuse falls to the right at kSlopeDegrees and
    // passes kSlopeHeightAtNozzle under the nozzle.
    const float slope = std::tan(kSlopeDegrees * b2_pi / 180.0f);
    const float top = kSlopeHeightAtNozzle + (kNozzleX - kSlopeLeft) * slope;
    const float right = kNozzleX + kSlopeHeightAtNozzle / slope;
    const b2Vec2 triangle[3] = {{kSlopeLeft, 0.0f}, {right, 0.0f}, {kSlopeLeft, top}};
    b2PolygonShape shape;
    shape.Set(triangle, 3);
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.friction = kSlopeFriction;
    b2BodyDef groundDef;
    groundDef.type = b2_staticBody;
    box2d().CreateBody(&groundDef)->CreateFixture(&fixture);

    setBounds({tank, false});
    return fluid::Status::ok();
}

void GooPour::afterStep() {
    const long long springs = world().springCount();
    maxSprings_ = std::max(maxSprings_, springs);
    if (stepsTaken() % kSampleEvery == 0) springCounts_.push_back(springs);
}

void GooPour::writeMetrics(JsonWriter& json) const {
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("spring_count_every").integer(kSampleEvery);
    json.key("final_spring_count").integer(world().springCount());
    json.key("max_spring_count").integer(maxSprings_);
    json.key("poured").integer(world().particleCount());
    json.key("spring_count").beginArray();
    for (long long count : springCounts_) json.integer(count);
    json.endArray();
    json.endObject();
}

}  // namespace scenes
