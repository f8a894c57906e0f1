// Scene `water_wheel` (see water_wheel.h): tank with a fluid container and a static Box2D floor and
// walls on the same faces, the wheel jointed to a static ground body, a nozzle above, a floor drain.
#include "scenes/water_wheel.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <box2d/box2d.h>

#include "scenes/body_queries.h"

namespace scenes {

int WaterWheel::defaultSteps() const { return framesFor(6.0, options().dt); }

fluid::Status WaterWheel::build() {
    const float spacing =
        kDefaultSpacing * std::sqrt(float(defaultParticles()) / float(particleTarget()));
    const fluid::Aabb tank{{0.0f, 0.0f}, {kTankWidth, kTankHeight}};
    fluid::Status status = createTankWorld(spacing, tank, kWallThickness);
    if (!status) return status;

    fluid::Result<fluid::MaterialId> water = world().createMaterial(waterIgnoringTank());
    if (!water) return water.status;
    fluid::NozzleDef nozzle;
    nozzle.position = {kAxleX + kNozzleOffset, kNozzleY};
    nozzle.velocity = {0.0f, -kNozzleSpeed};
    nozzle.width = kNozzleWidth;
    nozzle.material = water.value;
    fluid::Result<fluid::NozzleId> created = world().createNozzle(nozzle);
    if (!created) return created.status;


    b2BodyDef groundDef;
    groundDef.type = b2_staticBody;
    groundDef.position.Set(kAxleX, kAxleY);
    b2Body* ground = box2d().CreateBody(&groundDef);

    b2BodyDef wheelDef;
    wheelDef.type = b2_dynamicBody;
    wheelDef.position.Set(kAxleX, kAxleY);
    wheel_ = box2d().CreateBody(&wheelDef);
    b2CircleShape hub;
    hub.m_radius = kHubRadius;
    b2FixtureDef fixture;
    fixture.density = kWheelDensity;
    fixture.friction = kWheelFriction;
    fixture.shape = &hub;
    wheel_->CreateFixture(&fixture);
    // Paddles radiate from the hub's rim: box k is centred half a paddle beyond the rim, along angle k 2pi/8.
    const float centre = kHubRadius + 0.5f * kPaddleLength;
    for (int k = 0; k < kPaddles; ++k) {
        const float angle = float(k) * 2.0f * b2_pi / float(kPaddles);
        b2PolygonShape paddle;
        paddle.SetAsBox(0.5f * kPaddleLength, 0.5f * kPaddleThickness,
                        b2Vec2(centre * std::cos(angle), centre * std::sin(angle)), angle);
        fixture.shape = &paddle;
        wheel_->CreateFixture(&fixture);
    }

    b2RevoluteJointDef joint;
    joint.Initialize(ground, wheel_, b2Vec2(kAxleX, kAxleY));
    box2d().CreateJoint(&joint);

    setBounds({tank, false});
    return fluid::Status::ok();
}

void WaterWheel::beforeStep() {
    // The drain: the bottom kDrainHeight of the tank (and anything pushed below its floor).
    const fluid::Aabb& tank = bounds().tank;
    const float s = world().spacing();
    drained_ += world().destroyParticlesInBox(
        {{tank.lower.x - s, tank.lower.y - s}, {tank.upper.x + s, tank.lower.y + kDrainHeight}});
}

void WaterWheel::afterStep() { omega_.push_back(wheel_->GetAngularVelocity()); }

double WaterWheel::meanAngularVelocity() const {
    if (omega_.empty()) return std::numeric_limits<double>::quiet_NaN();
    const std::size_t window = static_cast<std::size_t>(std::max(1, framesFor(1.0, options().dt)));
    const std::size_t first = omega_.size() > window ? omega_.size() - window : 0;
    double sum = 0.0;
    for (std::size_t i = first; i < omega_.size(); ++i) sum += omega_[i];
    return sum / double(omega_.size() - first);
}

void WaterWheel::writeMetrics(JsonWriter& json) const {
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("angular_velocity").number(meanAngularVelocity());
    json.key("final_angle").number(wheel_->GetAngle());
    json.key("drained").integer(drained_);
    json.key("angular_velocity_series").numbers(omega_);
    json.endObject();
}

}  // namespace scenes
