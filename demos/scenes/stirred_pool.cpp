// Scene `stirred_pool` (see stirred_pool.h): a fluid container, a static chain floor with gentle bumps,
// water filled above the chain's highest point, and a kinematic paddle driven every frame.
#include "scenes/stirred_pool.h"

#include <algorithm>
#include <cmath>

#include <box2d/box2d.h>

namespace scenes {

int StirredPool::defaultSteps() const { return framesFor(6.0, options().dt); }

float StirredPool::floorCurve(float x) {
    return kFloorBase + kFloorAmplitude * std::sin(2.0f * b2_pi * x / kFloorWavelength);
}

fluid::Status StirredPool::build() {
    const float fillHeight = kDepth - kFillBottom;
    // s = sqrt(area / N) over the filled box, rounded so that a whole number of spacings spans its height.
    const float spacing = latticeSpacing(kTankWidth * fillHeight, particleTarget(), fillHeight);
    const fluid::Aabb tank{{0.0f, 0.0f}, {kTankWidth, kTankHeight}};
    fluid::WorldDef def = worldDef(spacing);
    def.container.enabled = true;
    def.container.box = tank;
    fluid::Status status = createCoupledWorld(def);
    if (!status) return status;

    fluid::Result<fluid::MaterialId> water = world().createMaterial(fluid::MaterialDef{});
    if (!water) return water.status;
    fluid::FillDef fill;
    fill.material = water.value;
    // Lattice sites above the chain, and none whose particle disc would overlap the paddle: the fill is
    // split into boxes on lattice lines around it (left, right, and the column below it).
    const double s = spacing;
    const float gapLow = float(s * std::floor((kPaddleX - 0.5f * kPaddleWidth) / s));
    const float gapHigh = float(s * std::ceil((kPaddleX + 0.5f * kPaddleWidth) / s));
    const float belowPaddle =
        kFillBottom + float(s * std::floor((kPaddleY - 0.5f * kPaddleHeight - kFillBottom) / s + 1e-4));
    const fluid::Aabb boxes[] = {{{0.0f, kFillBottom}, {gapLow, kDepth}},
                                 {{gapHigh, kFillBottom}, {kTankWidth, kDepth}},
                                 {{gapLow, kFillBottom}, {gapHigh, belowPaddle}}};
    for (const fluid::Aabb& box : boxes) {
        fluid::Result<int> filled = world().fillBox(box, fill);
        if (!filled) return filled.status;
    }

    // The chain floor. Box2D 2.4 chains are one-sided, the normal to the right of each edge's direction:
    // the vertices run from right to left so that the normal points up, into the water; the ghost
    // vertices continue the curve one step beyond each end.
    const int segments = static_cast<int>(std::lround(kTankWidth / kFloorVertexStep));
    for (int k = 0; k <= segments; ++k) {
        const float x = kTankWidth * float(k) / float(segments);
        floor_.push_back({x, floorCurve(x)});
    }
    std::vector<b2Vec2> chain;
    for (auto it = floor_.rbegin(); it != floor_.rend(); ++it) chain.emplace_back(it->x, it->y);
    const b2Vec2 before(kTankWidth + kFloorVertexStep, floorCurve(kTankWidth + kFloorVertexStep));
    const b2Vec2 after(-kFloorVertexStep, floorCurve(-kFloorVertexStep));
    b2ChainShape shape;
    shape.CreateChain(chain.data(), static_cast<int32>(chain.size()), before, after);
    b2BodyDef groundDef;
    groundDef.type = b2_staticBody;
    b2Body* ground = box2d().CreateBody(&groundDef);
    ground->CreateFixture(&shape, 0.0f);

    b2BodyDef paddleDef;
    paddleDef.type = b2_kinematicBody;
    paddleDef.position.Set(kPaddleX, kPaddleY);
    paddle_ = box2d().CreateBody(&paddleDef);
    b2PolygonShape box;
    box.SetAsBox(0.5f * kPaddleWidth, 0.5f * kPaddleHeight);
    paddle_->CreateFixture(&box, 0.0f);

    setBounds({tank, false});
    return fluid::Status::ok();
}

void StirredPool::beforeStep() {
    // Velocities at the frame's midpoint, so that the paddle's pose integrates the motion without drift
    // and returns to its start after every period.
    const double t = (double(stepsTaken()) + 0.5) * double(options().dt);
    const double phase = 2.0 * b2_pi * t / kPaddlePeriod;
    paddle_->SetLinearVelocity(b2Vec2(float(kPaddleSpeed * std::cos(phase)), 0.0f));
    paddle_->SetAngularVelocity(float(kPaddleSpin * std::sin(phase)));
}

float StirredPool::floorHeight(float x) const {
    if (!(x > floor_.front().x)) return floor_.front().y;
    if (!(x < floor_.back().x)) return floor_.back().y;
    const float step = floor_[1].x - floor_[0].x;
    const int k = std::min(static_cast<int>(floor_.size()) - 2, static_cast<int>((x - floor_[0].x) / step));
    const fluid::Vec2 a = floor_[k], b = floor_[k + 1];
    return a.y + (x - a.x) / (b.x - a.x) * (b.y - a.y);
}

int StirredPool::countBehindSolidWalls() const {
    const float depth = 0.1f * world().spacing();
    const fluid::Vec2* x = world().positions();
    int count = 0;
    for (int i = 0; i < world().particleCount(); ++i) {
        if (x[i].y < floorHeight(x[i].x) - depth) ++count;
    }
    return count;
}

void StirredPool::afterStep() { maxBehindChain_ = std::max(maxBehindChain_, countBehindSolidWalls()); }

void StirredPool::writeMetrics(JsonWriter& json) const {
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("paddle_x").number(paddle_->GetPosition().x);
    json.key("paddle_angle").number(paddle_->GetAngle());
    json.key("behind_chain_max").integer(maxBehindChain_);
    json.endObject();
}

}  // namespace scenes
