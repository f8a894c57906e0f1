// Scene `jelly_drop` (see jelly_drop.h): a tank with a fluid container and a static Box2D floor and
// walls on the same faces, three static obstacles on the floor, an elastic block above each.
#include "scenes/jelly_drop.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <box2d/box2d.h>

#include "scenes/body_queries.h"

namespace scenes {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

float JellyDrop::stiffness(int block) {
    static const float values[kBlocks] = {40.0f, 120.0f, 400.0f};
    return values[block % kBlocks];
}

const char* JellyDrop::obstacleName(int block) {
    static const char* const names[kBlocks] = {"wedge", "circle", "box"};
    return names[block % kBlocks];
}

int JellyDrop::defaultSteps() const { return framesFor(5.0, options().dt); }

fluid::Status JellyDrop::build() {
    const float blockArea = kBlockSize * kBlockSize;
    // s = sqrt(3 * 0.09 / N), rounded so that a whole number of spacings spans a block's side.
    const float spacing = latticeSpacing(float(kBlocks) * blockArea, particleTarget(), kBlockSize);
    const fluid::Aabb tank{{0.0f, 0.0f}, {kTankWidth, kTankHeight}};
    fluid::Status status = createTankWorld(spacing, tank, kWallThickness);
    if (!status) return status;

    fluid::Result<fluid::MaterialId> jelly = world().createMaterial(waterIgnoringTank());
    if (!jelly) return jelly.status;


    // The obstacles: one static body, one fixture each, in the default collision category (the jelly
    // collides with them; only the tank walls are left to the fluid's container).
    b2BodyDef groundDef;
    groundDef.type = b2_staticBody;
    b2Body* ground = box2d().CreateBody(&groundDef);
    b2FixtureDef fixture;
    fixture.friction = kObstacleFriction;
    float obstacleTop[kBlocks];
    {
        const float x = kFirstX;
        const b2Vec2 wedge[3] = {{x - 0.5f * kWedgeWidth, 0.0f},
                                 {x + 0.5f * kWedgeWidth, 0.0f},
                                 {x + kWedgeApexOffset, kWedgeHeight}};
        b2PolygonShape shape;
        shape.Set(wedge, 3);
        fixture.shape = &shape;
        ground->CreateFixture(&fixture);
        obstacleTop[0] = kWedgeHeight;
    }
    {
        b2CircleShape shape;
        shape.m_p.Set(kFirstX + kPitch, kCircleRadius);
        shape.m_radius = kCircleRadius;
        fixture.shape = &shape;
        ground->CreateFixture(&fixture);
        obstacleTop[1] = 2.0f * kCircleRadius;
    }
    {
        b2PolygonShape shape;
        shape.SetAsBox(0.5f * kSlabWidth, 0.5f * kSlabHeight, b2Vec2(kFirstX + 2.0f * kPitch, 0.5f * kSlabHeight),
                       0.0f);
        fixture.shape = &shape;
        ground->CreateFixture(&fixture);
        obstacleTop[2] = kSlabHeight;
    }

    static const std::uint32_t colors[kBlocks] = {0xff40d060u, 0xffe0c030u, 0xffe05050u};
    for (int k = 0; k < kBlocks; ++k) {
        const float x = kFirstX + float(k) * kPitch;
        const float bottom = obstacleTop[k] + kDropHeight;
        fluid::ObjectDef object;
        object.kind = fluid::ObjectKind::elastic;
        object.material = jelly.value;
        object.stiffness = stiffness(k);
        object.color = colors[k];
        const fluid::Aabb box{{x - 0.5f * kBlockSize, bottom}, {x + 0.5f * kBlockSize, bottom + kBlockSize}};
        if (options().noSprings) {  // the same particles as plain fluid: what springs cost
            fluid::FillDef fill;
            fill.material = jelly.value;
            fill.color = colors[k];
            fluid::Result<int> filled = world().fillBox(box, fill);
            if (!filled) return filled.status;
            continue;
        }
        fluid::Result<fluid::ObjectId> created = world().createObjectBox(box, object);
        if (!created) return created.status;
        Block block;
        block.object = created.value;
        block.stiffness = object.stiffness;
        blocks_.push_back(block);
    }

    setBounds({tank, false});
    return fluid::Status::ok();
}

void JellyDrop::afterStep() {
    const int window = std::max(1, framesFor(1.0, options().dt));
    const bool sampling = stepsTaken() >= std::max(1, plannedSteps() - window + 1);
    for (Block& block : blocks_) {
        block.lastError = recovery_.rmsDistance(world(), block.object) / double(kBlockSize);
        block.measured = true;
        if (!sampling) continue;
        // A NaN sample makes the maximum NaN for good: a lost block cannot pass unnoticed.
        if (block.frames == 0 || std::isnan(block.lastError)) {
            block.maxError = block.lastError;
        } else if (!std::isnan(block.maxError)) {
            block.maxError = std::max(block.maxError, block.lastError);
        }
        ++block.frames;
    }
}

std::vector<JellyDrop::BlockFigures> JellyDrop::blockFigures() const {
    std::vector<BlockFigures> figures;
    for (const Block& block : blocks_) {
        BlockFigures f;
        f.stiffness = block.stiffness;
        f.recoveryError = block.measured ? block.lastError : kNaN;
        f.maxRecoveryError = block.frames > 0 ? block.maxError : kNaN;
        f.frames = block.frames;
        fluid::Result<fluid::ObjectInfo> info = world().objectInfo(block.object);
        if (info) {
            f.particles = info.value.particleCount;
            f.springs = info.value.springCount;
            f.x = info.value.centerOfMass.x;
            f.y = info.value.centerOfMass.y;
        } else {
            f.x = f.y = kNaN;
        }
        figures.push_back(f);
    }
    return figures;
}

double JellyDrop::maxRecoveryError() const {
    double worst = kNaN;
    for (const BlockFigures& f : blockFigures()) {
        if (std::isnan(f.maxRecoveryError)) return kNaN;
        worst = std::isnan(worst) ? f.maxRecoveryError : std::max(worst, f.maxRecoveryError);
    }
    return worst;
}

void JellyDrop::writeMetrics(JsonWriter& json) const {
    const std::vector<BlockFigures> figures = blockFigures();
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("block_size").number(kBlockSize);
    json.key("max_recovery_error").number(maxRecoveryError());
    json.key("recovery_errors").beginArray();
    for (const BlockFigures& f : figures) json.number(f.recoveryError);
    json.endArray();
    json.key("stiffnesses").beginArray();
    for (const BlockFigures& f : figures) json.number(f.stiffness);
    json.endArray();
    json.key("blocks").beginArray();
    for (std::size_t k = 0; k < figures.size(); ++k) {
        const BlockFigures& f = figures[k];
        json.beginObject();
        json.key("obstacle").string(obstacleName(int(k)));
        json.key("stiffness").number(f.stiffness);
        json.key("recovery_error").number(f.recoveryError);
        json.key("max_recovery_error").number(f.maxRecoveryError);
        json.key("frames").integer(f.frames);
        json.key("particles").integer(f.particles);
        json.key("springs").integer(f.springs);
        json.key("x").number(f.x);
        json.key("y").number(f.y);
        json.endObject();
    }
    json.endArray();
    json.endObject();
}

}  // namespace scenes
