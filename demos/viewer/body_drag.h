// Dragging a dynamic Box2D body with the mouse: a b2MouseJoint from a static ground body the drag
// creates to the body under the cursor, both destroyed on release, so the scene's world is left as it was.
#pragma once

#include <box2d/box2d.h>

namespace viewer {

class BodyDrag {
public:
    BodyDrag() = default;
    BodyDrag(const BodyDrag&) = delete;
    BodyDrag& operator=(const BodyDrag&) = delete;
    ~BodyDrag() { end(); }

    /// Starts dragging the dynamic body with a fixture under point [m], if any; false when there is
    /// none or world is null (a fluid-only scene).
    bool begin(b2World* world, b2Vec2 point);
    /// Moves the drag target to point [m]; nothing when not dragging.
    void moveTo(b2Vec2 point);
    /// Releases the body: destroys the joint and the ground body. Call before the world is destroyed.
    void end();
    bool active() const { return joint_ != nullptr; }

private:
    b2World* world_ = nullptr;
    b2Body* ground_ = nullptr;
    b2MouseJoint* joint_ = nullptr;
};

}  // namespace viewer
