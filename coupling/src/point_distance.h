// Distance from a point to a convex Box2D distance proxy (a point, a segment or a convex polygon, its
// skin radius not included), in closed form: the same answer as b2Distance with useRadii = false for a
// one-vertex second proxy, at a fraction of its cost (GJK iterates; a box takes four edge tests here).
// The contact search asks this once per particle near each fixture, every substep.
#pragma once

#include <box2d/b2_distance.h>

namespace coupling {

struct PointDistance {
    float distance = 0.0f;  ///< 0 when the point lies inside (or on) a polygon [m]
    b2Vec2 closest;         ///< the proxy's point nearest to p (p itself when inside)
};

/// Closest point of the proxy's convex hull to p; the vertices of a polygon proxy run counter-clockwise
/// (as b2PolygonShape keeps them).
PointDistance pointToProxy(const b2DistanceProxy& proxy, const b2Vec2& p);

}  // namespace coupling
