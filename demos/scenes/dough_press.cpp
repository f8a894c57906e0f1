// Scene `dough_press` (see dough_press.h): a tank with a fluid container and a static Box2D floor and
// walls on the same faces, two blocks on the floor, and a kinematic press above each driven by velocity
// every frame (down, hold, up), so that both blocks get exactly the same press motion.
#include "scenes/dough_press.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <box2d/box2d.h>

#include "scenes/body_queries.h"

namespace scenes {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

int DoughPress::defaultSteps() const { return framesFor(5.0, options().dt); }

fluid::Status DoughPress::build() {
    // s = sqrt(2 * 0.125 / N), rounded so that a whole number of spacings spans a block's height.
    const float spacing = latticeSpacing(2.0f * kBlockWidth * kBlockHeight, particleTarget(), kBlockHeight);
    const fluid::Aabb tank{{0.0f, 0.0f}, {kTankWidth, kTankHeight}};
    fluid::Status status = createTankWorld(spacing, tank, kWallThickness);
    if (!status) return status;

    fluid::Result<fluid::MaterialId> material = world().createMaterial(waterIgnoringTank());
    if (!material) return material.status;


    static const std::uint32_t colors[2] = {0xffe0a050u, 0xff50b0e0u};
    for (int k = 0; k < 2; ++k) {
        const float x = kFirstX + float(k) * kPitch;
        fluid::ObjectDef object;
        object.kind = k == 0 ? fluid::ObjectKind::plastic : fluid::ObjectKind::elastic;
        object.material = material.value;
        object.stiffness = kStiffness;
        if (k == 0) {
            object.yieldRatio = kYieldRatio;
            object.plasticity = kPlasticity;
        }
        object.color = colors[k];
        fluid::Result<fluid::ObjectId> created =
            world().createObjectBox({{x - 0.5f * kBlockWidth, 0.0f}, {x + 0.5f * kBlockWidth, kBlockHeight}}, object);
        if (!created) return created.status;

        b2BodyDef pressDef;
        pressDef.type = b2_kinematicBody;
        pressDef.position.Set(x, kBlockHeight + kPressGap + 0.5f * kPressSize);
        b2Body* press = box2d().CreateBody(&pressDef);
        b2PolygonShape box;
        box.SetAsBox(0.5f * kPressSize, 0.5f * kPressSize);
        b2FixtureDef fixture;
        fixture.shape = &box;
        fixture.density = kPressDensity;
        fixture.friction = kPressFriction;
        press->CreateFixture(&fixture);

        Block block;
        block.object = created.value;
        block.press = press;
        blocks_.push_back(block);
        blocks_.back().originalTop = topSurface(created.value, x);
    }

    setBounds({tank, false});
    return fluid::Status::ok();
}

float DoughPress::approach(const b2Body* press, float target, float speed) const {
    const float bottom = press->GetPosition().y - 0.5f * kPressSize;
    const float dt = options().dt;
    const float distance = target - bottom;
    return std::clamp(distance / dt, -speed, speed);
}

void DoughPress::beforeStep() {
    // The frames taken so far decide the phase (the same frame counts as afterStep's): rest, down then
    // hold from kPressStart, up then rest from kRelease.
    const float dt = options().dt;
    const int pressStart = framesFor(kPressStart, dt), release = framesFor(kRelease, dt);
    const float down = kBlockHeight - kPressDepth, up = kBlockHeight + kLiftClearance;
    for (Block& block : blocks_) {
        float v = 0.0f;
        if (stepsTaken() >= release) {
            v = approach(block.press, up, kLiftSpeed);
        } else if (stepsTaken() >= pressStart) {
            v = approach(block.press, down, kPressSpeed);
        }
        block.press->SetLinearVelocity(b2Vec2(0.0f, v));
        block.press->SetAngularVelocity(0.0f);
    }
}

double DoughPress::topSurface(fluid::ObjectId object, float x) const {
    const fluid::Vec2* p = world().positions();
    const fluid::ObjectId* owner = world().objects();
    double top = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < world().particleCount(); ++i) {
        if (owner[i] != object || !(std::fabs(p[i].x - x) <= kProbeHalfWidth)) continue;
        top = std::max(top, double(p[i].y));
    }
    return std::isfinite(top) ? top : kNaN;
}

double DoughPress::dentDepth(int block) const {
    const Block& b = blocks_[block];
    return b.originalTop - topSurface(b.object, b.press->GetPosition().x);
}

void DoughPress::afterStep() {
    const float dt = options().dt;
    const int window = std::max(1, framesFor(kRetainedWindow, dt));
    const int firstRetained = std::max(1, plannedSteps() - window + 1);
    const int pressStart = framesFor(kPressStart, dt), release = framesFor(kRelease, dt);
    // The whole window must begin kRetainedDelay or more after release, or the retained dent stays NaN.
    const bool retainedValid = firstRetained - 1 >= release + framesFor(kRetainedDelay, dt);
    for (int k = 0; k < static_cast<int>(blocks_.size()); ++k) {
        Block& block = blocks_[k];
        const double depth = dentDepth(k);
        block.lastDepth = depth;
        block.stepped = true;
        if (stepsTaken() == pressStart) block.depthBeforePress = depth;
        if (stepsTaken() >= pressStart && stepsTaken() <= release)
            block.pressedDepth = std::isnan(depth) ? depth : std::max(block.pressedDepth, depth);
        if (retainedValid && stepsTaken() >= firstRetained) {
            block.retainedSum += depth;
            ++block.retainedFrames;
        }
    }
}

DoughPress::BlockFigures DoughPress::blockFigures(int k) const {
    const Block& block = blocks_[k];
    BlockFigures f;
    const int pressStart = framesFor(kPressStart, options().dt);
    f.depthBeforePress = stepsTaken() >= pressStart ? block.depthBeforePress : kNaN;
    f.pressedDepth = stepsTaken() >= pressStart ? block.pressedDepth : kNaN;
    f.retainedDepth = block.retainedFrames > 0 ? block.retainedSum / block.retainedFrames : kNaN;
    f.retainedFrames = block.retainedFrames;
    f.finalDepth = block.stepped ? block.lastDepth : kNaN;
    f.retainedFraction = f.retainedDepth / f.pressedDepth;
    fluid::Result<fluid::ObjectInfo> info = world().objectInfo(block.object);
    if (info) {
        f.particles = info.value.particleCount;
        f.springs = info.value.springCount;
    }
    return f;
}

void DoughPress::writeMetrics(JsonWriter& json) const {
    const BlockFigures dough = blockFigures(0), elastic = blockFigures(1);
    const float dt = options().dt;
    const int window = std::max(1, framesFor(kRetainedWindow, dt));
    const int firstRetained = std::max(1, plannedSteps() - window + 1);
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("dough_dent_retained").number(dough.retainedFraction);
    json.key("elastic_dent_retained").number(elastic.retainedFraction);
    json.key("dough_dent_pressed").number(dough.pressedDepth);
    json.key("elastic_dent_pressed").number(elastic.pressedDepth);
    json.key("dough_dent_final").number(dough.finalDepth);
    json.key("elastic_dent_final").number(elastic.finalDepth);
    json.key("dough_dent_retained_depth").number(dough.retainedDepth);
    json.key("elastic_dent_retained_depth").number(elastic.retainedDepth);
    // The same fraction measured from the surface at t = kPressStart, so that settling under gravity
    // before the press (not a dent) is left out of both depths.
    json.key("dough_dent_retained_settled")
        .number((dough.retainedDepth - dough.depthBeforePress) / (dough.pressedDepth - dough.depthBeforePress));
    json.key("elastic_dent_retained_settled")
        .number((elastic.retainedDepth - elastic.depthBeforePress) / (elastic.pressedDepth - elastic.depthBeforePress));
    json.key("dough_dent_before_press").number(dough.depthBeforePress);
    json.key("elastic_dent_before_press").number(elastic.depthBeforePress);
    json.key("retained_window").beginArray();
    json.number(double(firstRetained - 1) * dt).number(double(plannedSteps()) * dt);
    json.endArray();
    json.key("retained_frames").integer(dough.retainedFrames);
    json.key("press_depth").number(kPressDepth);
    json.key("dough_springs").integer(dough.springs);
    json.key("elastic_springs").integer(elastic.springs);
    json.key("dough_particles").integer(dough.particles);
    json.key("elastic_particles").integer(elastic.particles);
    json.key("press_bottom_final").number(blocks_[0].press->GetPosition().y - 0.5f * kPressSize);
    json.endObject();
}

}  // namespace scenes
