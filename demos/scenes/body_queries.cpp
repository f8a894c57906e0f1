// Box2D helpers shared by the scenes with bodies (see body_queries.h).
#include "scenes/body_queries.h"

#include <box2d/b2_distance.h>

namespace scenes {
namespace {

// Stops the AABB query at the first fixture whose shape lies within the distance of the point.
class NearFixtureQuery : public b2QueryCallback {
public:
    NearFixtureQuery(const b2Vec2& point, float distance) : point_(point), distance_(distance) {
        pointProxy_.Set(&point_, 1, 0.0f);
        query_.lowerBound = point - b2Vec2(distance, distance);
        query_.upperBound = point + b2Vec2(distance, distance);
    }

    const b2AABB& box() const { return query_; }
    bool found() const { return found_; }

    bool ReportFixture(b2Fixture* fixture) override {
        if (fixture->IsSensor()) return true;
        const b2Shape* shape = fixture->GetShape();
        const b2Transform& xf = fixture->GetBody()->GetTransform();
        // The callback names the fixture, not the child: test each child whose box overlaps (chains).
        for (int32 child = 0; child < shape->GetChildCount(); ++child) {
            b2AABB box;
            shape->ComputeAABB(&box, xf, child);
            if (!b2TestOverlap(box, query_)) continue;
            b2DistanceInput input;
            input.proxyA.Set(shape, child);
            input.proxyB = pointProxy_;
            input.transformA = xf;
            input.transformB.SetIdentity();
            input.useRadii = true;
            b2SimplexCache cache;
            cache.count = 0;
            b2DistanceOutput output;
            b2Distance(&output, &cache, &input);
            if (output.distance <= distance_) {
                found_ = true;
                return false;
            }
        }
        return true;
    }

private:
    b2Vec2 point_;
    float distance_;
    b2DistanceProxy pointProxy_;
    b2AABB query_;
    bool found_ = false;
};

}  // namespace

int countMovingBodies(const b2World& world) {
    int count = 0;
    for (const b2Body* body = world.GetBodyList(); body; body = body->GetNext()) {
        if (body->GetType() != b2_staticBody) ++count;
    }
    return count;
}

bool nearFixture(const b2World& world, const b2Vec2& point, float distance) {
    NearFixtureQuery query(point, distance);
    world.QueryAABB(&query, query.box());
    return query.found();
}

b2Body* createStaticTank(b2World& world, const fluid::Aabb& tank, float thickness) {
    b2BodyDef bodyDef;
    bodyDef.type = b2_staticBody;
    b2Body* body = world.CreateBody(&bodyDef);
    const float t = thickness;
    const float width = tank.upper.x - tank.lower.x, height = tank.upper.y - tank.lower.y;
    b2PolygonShape box;
    b2FixtureDef wall;
    wall.shape = &box;
    wall.filter.categoryBits = kTankCategory;
    // Floor, under the whole tank and both walls.
    const float middle = 0.5f * (tank.lower.x + tank.upper.x);
    box.SetAsBox(0.5f * width + t, 0.5f * t, b2Vec2(middle, tank.lower.y - 0.5f * t), 0.0f);
    body->CreateFixture(&wall);
    // Side walls, from the floor's top to the tank's top.
    box.SetAsBox(0.5f * t, 0.5f * height, b2Vec2(tank.lower.x - 0.5f * t, tank.lower.y + 0.5f * height), 0.0f);
    body->CreateFixture(&wall);
    box.SetAsBox(0.5f * t, 0.5f * height, b2Vec2(tank.upper.x + 0.5f * t, tank.lower.y + 0.5f * height), 0.0f);
    body->CreateFixture(&wall);
    return body;
}

}  // namespace scenes
