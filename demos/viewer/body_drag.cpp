// Mouse drag of a Box2D body (see body_drag.h).
#include "body_drag.h"

namespace viewer {
namespace {

// The first dynamic, non-sensor fixture containing the point.
class PointQuery : public b2QueryCallback {
public:
    explicit PointQuery(b2Vec2 point) : point_(point) {}
    bool ReportFixture(b2Fixture* fixture) override {
        b2Body* body = fixture->GetBody();
        if (body->GetType() != b2_dynamicBody || fixture->IsSensor() || !fixture->TestPoint(point_)) return true;
        found = body;
        return false;  // stop the query
    }
    b2Body* found = nullptr;

private:
    b2Vec2 point_;
};

}  // namespace

bool BodyDrag::begin(b2World* world, b2Vec2 point) {
    end();
    if (!world) return false;
    PointQuery query(point);
    const b2Vec2 d(0.001f, 0.001f);
    b2AABB box;
    box.lowerBound = point - d;
    box.upperBound = point + d;
    world->QueryAABB(&query, box);
    if (!query.found) return false;

    b2BodyDef groundDef;  // static, no fixtures: only an anchor for the joint
    ground_ = world->CreateBody(&groundDef);
    b2MouseJointDef def;
    def.bodyA = ground_;
    def.bodyB = query.found;
    def.target = point;
    def.maxForce = 1000.0f * query.found->GetMass();
    b2LinearStiffness(def.stiffness, def.damping, 5.0f, 0.7f, def.bodyA, def.bodyB);
    joint_ = static_cast<b2MouseJoint*>(world->CreateJoint(&def));
    world_ = world;
    query.found->SetAwake(true);
    return true;
}

void BodyDrag::moveTo(b2Vec2 point) {
    if (joint_) joint_->SetTarget(point);
}

void BodyDrag::end() {
    if (!world_) return;
    if (joint_) world_->DestroyJoint(joint_);
    if (ground_) world_->DestroyBody(ground_);
    joint_ = nullptr;
    ground_ = nullptr;
    world_ = nullptr;
}

}  // namespace viewer
