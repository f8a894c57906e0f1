// The contact search's closed-form point distance (coupling/src/point_distance.h) against Box2D's own
// b2Distance (GJK) for points around and inside a rotated box, an irregular convex polygon, a circle's
// centre and an edge: the same distance within 2e-6 m and the same closest point within 1e-4 m (GJK's own rounding).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <box2d/box2d.h>

#include "point_distance.h"

namespace {

b2DistanceOutput gjk(const b2DistanceProxy& proxy, const b2Vec2& p) {
    b2Vec2 vertex = p;
    b2DistanceProxy point;
    point.m_vertices = &vertex;
    point.m_count = 1;
    point.m_radius = 0.0f;
    b2DistanceInput in;
    in.proxyA = proxy;
    in.proxyB = point;
    in.transformA.SetIdentity();
    in.transformB.SetIdentity();
    in.useRadii = false;
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput out;
    b2Distance(&out, &cache, &in);
    return out;
}

// Random points in a box 2 m around the origin; counts how many were outside the shape.
int compareAround(const b2Shape& shape, int child, unsigned seed) {
    b2DistanceProxy proxy;
    proxy.Set(&shape, child);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int outside = 0;
    for (int k = 0; k < 4000; ++k) {
        const b2Vec2 p(u(rng), u(rng));
        const coupling::PointDistance mine = coupling::pointToProxy(proxy, p);
        const b2DistanceOutput ref = gjk(proxy, p);
        INFO("point (" << p.x << ", " << p.y << "): closed form " << mine.distance << ", b2Distance " << ref.distance);
        REQUIRE(std::fabs(mine.distance - ref.distance) < 2e-6f);
        if (ref.distance > 1e-4f) {
            ++outside;
            // GJK's closest point carries its barycentric rounding (up to 4e-5 m here at equal distance).
            REQUIRE((mine.closest - ref.pointA).Length() < 1e-4f);
            REQUIRE(std::fabs((p - mine.closest).Length() - mine.distance) < 1e-6f);
        }
    }
    return outside;
}

}  // namespace

TEST_CASE("closed-form point distance equals b2Distance for boxes, polygons, circles and edges", "[coupling][contact]") {
    b2PolygonShape box;
    box.SetAsBox(0.3f, 0.1f, b2Vec2(0.1f, -0.05f), 0.4f);
    const int boxOutside = compareAround(box, 0, 1);
    CHECK(boxOutside > 3000);  // most points outside, some inside
    CHECK(boxOutside < 4000);

    b2PolygonShape hexagon;
    const b2Vec2 corners[6] = {{0.5f, 0.0f}, {0.2f, 0.4f}, {-0.3f, 0.35f}, {-0.45f, -0.1f}, {-0.1f, -0.5f}, {0.35f, -0.3f}};
    hexagon.Set(corners, 6);
    CHECK(compareAround(hexagon, 0, 2) < 4000);

    b2CircleShape circle;
    circle.m_p.Set(0.2f, -0.1f);
    circle.m_radius = 0.25f;
    CHECK(compareAround(circle, 0, 3) == 4000);  // the core of a circle is its centre

    b2EdgeShape edge;
    edge.SetTwoSided(b2Vec2(-0.4f, 0.3f), b2Vec2(0.5f, -0.2f));
    CHECK(compareAround(edge, 0, 4) == 4000);
}
