// Scene `zero_gravity` (see zero_gravity.h).
#include "scenes/zero_gravity.h"

#include <algorithm>
#include <cmath>

namespace scenes {

int ZeroGravity::defaultSteps() const { return framesFor(2.0, options().dt); }

fluid::Status ZeroGravity::build() {
    const float discArea = 3.14159265f * kRadius * kRadius;
    const float spacing = std::sqrt(2.0f * discArea / float(particleTarget()));
    fluid::WorldDef def = worldDef(spacing);
    def.gravity = fluid::Vec2{0.0f, 0.0f};
    fluid::Status status = createWorld(def);
    if (!status) return status;
    fluid::Result<fluid::MaterialId> water = world().createMaterial(fluid::MaterialDef{});
    if (!water) return water.status;
    fluid::FillDef fill;
    fill.material = water.value;
    fill.velocity = fluid::Vec2{kSpeed, 0.0f};
    fluid::Result<int> left = world().fillCircle({-2.0f * kRadius, 0.5f * kOffset}, kRadius, fill);
    if (!left) return left.status;
    fill.velocity = fluid::Vec2{-kSpeed, 0.0f};
    fluid::Result<int> right = world().fillCircle({2.0f * kRadius, -0.5f * kOffset}, kRadius, fill);
    if (!right) return right.status;

    initial_ = totalMomentum();
    scale_ = 0.0;
    for (int i = 0; i < world().particleCount(); ++i)
        scale_ += world().particleMass(world().materials()[i]) * fluid::length(world().velocities()[i]);
    setBounds({fluid::Aabb{{-kRegion, -kRegion}, {kRegion, kRegion}}, false});
    return fluid::Status::ok();
}

fluid::Vec2d ZeroGravity::totalMomentum() const {
    fluid::Vec2d p{0.0, 0.0};
    const fluid::Vec2* v = world().velocities();
    const fluid::MaterialId* m = world().materials();
    for (int i = 0; i < world().particleCount(); ++i) {
        const double mass = world().particleMass(m[i]);
        p.x += mass * v[i].x;
        p.y += mass * v[i].y;
    }
    return p;
}

double ZeroGravity::momentumDrift() const {
    const fluid::Vec2d p = totalMomentum();
    return std::hypot(p.x - initial_.x, p.y - initial_.y) / scale_;
}

void ZeroGravity::afterStep() { maxDrift_ = std::max(maxDrift_, momentumDrift()); }

void ZeroGravity::writeMetrics(JsonWriter& json) const {
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("momentum_drift").number(momentumDrift());
    json.key("max_momentum_drift").number(maxDrift_);
    json.endObject();
}

}  // namespace scenes
