// Particle-fixture contact search with Box2D's b2ShapeCast and a closed-form point distance
// (point_distance.h); see fixture_contact.h.
// Deviation from the paper: Clavet et al. test overlap at the end of the step only, and report that
// thin or fast bodies tunnel; the swept test in the body's frame is ours.
#include "fixture_contact.h"

#include <algorithm>
#include <cmath>

#include "point_distance.h"

namespace coupling {
namespace {

// A point proxy of radius r (the particle); b2DistanceProxy keeps a pointer to the vertex.
struct ParticleProxy {
    b2Vec2 vertex{0.0f, 0.0f};
    b2DistanceProxy proxy;
    explicit ParticleProxy(float r) {
        proxy.m_vertices = &vertex;
        proxy.m_count = 1;
        proxy.m_radius = r;
    }
};

b2Transform at(const b2Vec2& p) {
    b2Transform xf;
    xf.Set(p, 0.0f);
    return xf;
}

// Disc of radius r from `from` along `translation` against the shape: true with the touching centre.
bool castDisc(const FixtureGeometry& g, const ParticleProxy& disc, const b2Vec2& from, const b2Vec2& translation,
              b2Vec2& center, b2Vec2& normal, float& lambda) {
    b2ShapeCastInput in;
    in.proxyA = g.proxy;
    in.proxyB = disc.proxy;
    in.transformA.SetIdentity();
    in.transformB = at(from);
    in.translationB = translation;
    b2ShapeCastOutput out;
    if (!b2ShapeCast(&out, &in)) return false;
    lambda = out.lambda;
    center = from + out.lambda * translation;
    normal = out.normal;
    return true;
}

}  // namespace

void FixtureGeometry::set(b2Fixture* f, int childIndex, float particleRadius) {
    fixture = f;
    child = childIndex;
    const b2Shape* shape = f->GetShape();
    proxy.Set(shape, childIndex);
    // Polygons, edges and chains carry Box2D's skin (b2_polygonRadius, 1 cm), the margin at which
    // bodies touch each other; the fluid wets the shape itself, so that a floating box displaces its
    // own area (with the skin, a 0.4 m x 0.16 m crate floated as if 2 cm wider and taller: 1 cm high).
    if (shape->GetType() != b2Shape::e_circle) proxy.m_radius = 0.0f;
    b2Transform identity;
    identity.SetIdentity();
    shape->ComputeAABB(&localBox, identity, childIndex);
    const b2Vec2 grow(particleRadius, particleRadius);
    localBox.lowerBound -= grow;
    localBox.upperBound += grow;
    solid = shape->GetType() == b2Shape::e_polygon || shape->GetType() == b2Shape::e_circle;
    if (shape->GetType() == b2Shape::e_polygon)
        localCentroid = static_cast<const b2PolygonShape*>(shape)->m_centroid;
    else if (shape->GetType() == b2Shape::e_circle)
        localCentroid = static_cast<const b2CircleShape*>(shape)->m_p;
    else
        localCentroid = localBox.GetCenter();
    extent = localBox.GetExtents().Length() * 2.0f;
}

ParticleContact findContact(const FixtureGeometry& g, const b2Vec2& start, const b2Vec2& end, float r) {
    ParticleContact c;
    // Quick reject: the swept segment's box misses the shape's box.
    const b2Vec2 lo = b2Min(start, end), hi = b2Max(start, end);
    if (hi.x < g.localBox.lowerBound.x || lo.x > g.localBox.upperBound.x || hi.y < g.localBox.lowerBound.y ||
        lo.y > g.localBox.upperBound.y)
        return c;

    const ParticleProxy disc(r);
    const float reach = r + g.proxy.m_radius;  // centre distance from the core shape at contact

    // 1. Swept: the particle's disc crosses into the shape during the substep.
    const b2Vec2 motion = end - start;
    float lambda = 0.0f;
    if (motion.LengthSquared() > 0.0f && castDisc(g, disc, start, motion, c.center, c.normal, lambda) && lambda > 0.0f) {
        c.kind = ParticleContact::kSurface;
        return c;
    }

    // 2. Resting: the end position lies within reach of the core shape.
    // Distance to the core shape (its skin radius not included), in closed form (point_distance.h;
    // b2Distance's GJK gave the same to 1e-6 m at several times the cost).
    const PointDistance core = pointToProxy(g.proxy, end);
    if (core.distance >= reach) return c;
    if (core.distance > 1e-6f) {
        c.normal = (1.0f / core.distance) * (end - core.closest);
        c.center = core.closest + reach * c.normal;
        c.kind = ParticleContact::kSurface;
        return c;
    }

    // 3. The centre is on or inside the core shape. Solid shapes: cast the disc back in from outside,
    // along the way it came (or radially), to the surface point in front of it.
    b2Vec2 way = start - end;
    if (way.LengthSquared() < 1e-12f) way = end - g.localCentroid;
    if (way.LengthSquared() < 1e-12f) way.Set(0.0f, 1.0f);
    way.Normalize();
    const float back = g.extent + 2.0f * reach;
    const b2Vec2 from = end + back * way;
    if (castDisc(g, disc, from, -back * way, c.center, c.normal, lambda)) c.kind = ParticleContact::kInside;
    return c;
}

bool distanceToShape(const FixtureGeometry& g, const b2Vec2& p, float& distance, b2Vec2& closest) {
    const PointDistance core = pointToProxy(g.proxy, p);
    distance = core.distance - g.proxy.m_radius;
    closest = core.closest;
    return core.distance > 1e-6f;
}

bool insideByMore(const b2Fixture* f, const b2Vec2& worldPoint, float depth) {
    const b2Shape* shape = f->GetShape();
    const b2Vec2 p = b2MulT(f->GetBody()->GetTransform(), worldPoint);
    if (shape->GetType() == b2Shape::e_circle) {
        const auto* circle = static_cast<const b2CircleShape*>(shape);
        return (p - circle->m_p).Length() < circle->m_radius - depth;
    }
    if (shape->GetType() == b2Shape::e_polygon) {
        // Inside the polygon by more than depth: behind every face plane by more than depth.
        const auto* poly = static_cast<const b2PolygonShape*>(shape);
        for (int i = 0; i < poly->m_count; ++i)
            if (b2Dot(poly->m_normals[i], p - poly->m_vertices[i]) > -depth) return false;
        return true;
    }
    return false;
}

}  // namespace coupling
