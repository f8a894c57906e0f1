// Where a particle meets one fixture child during a substep (Clavet et al. 2005 §6, with Box2D's own
// shape cast and a closed-form point distance): a swept test in the body's frame, so neither a fast
// particle, a thin wall nor a fast body lets a particle through, then a resting-contact test, then
// (for particles found inside a solid shape) the way out.
#pragma once

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

namespace coupling {

/// One fixture child prepared for particle tests, in the body's local frame. Not copyable: for chain
/// children the proxy points into its own buffer.
struct FixtureGeometry {
    b2Fixture* fixture = nullptr;
    int child = 0;
    b2DistanceProxy proxy;     ///< the child shape: a circle with its radius; polygons, edges and chains without Box2D's skin
    b2AABB localBox;           ///< the child's local AABB, grown by the particle radius
    b2Vec2 localCentroid;      ///< a point inside solid shapes (polygon centroid, circle centre)
    float extent = 0.0f;       ///< radius of a disc about localCentroid that holds the shape [m]
    bool solid = false;        ///< polygon or circle (has an inside); edges and chains do not

    FixtureGeometry() = default;
    FixtureGeometry(const FixtureGeometry&) = delete;
    FixtureGeometry& operator=(const FixtureGeometry&) = delete;
    FixtureGeometry(FixtureGeometry&&) noexcept = default;  // moved only before set()
    FixtureGeometry& operator=(FixtureGeometry&&) noexcept = default;

    /// Prepares child `child` of fixture for particles of collision radius particleRadius [m].
    void set(b2Fixture* f, int childIndex, float particleRadius);
};

/// A contact found for one particle.
struct ParticleContact {
    enum Kind { kNone, kSurface, kInside };
    Kind kind = kNone;
    b2Vec2 center;  ///< local position of the particle centre touching the surface
    b2Vec2 normal;  ///< local outward unit normal at the contact
};

/// Tests a particle (collision radius r) that moved from local position `start` to `end` (both in
/// the body's frame, start at the substep's beginning pose, end at its predicted end pose).
ParticleContact findContact(const FixtureGeometry& g, const b2Vec2& start, const b2Vec2& end, float r);

/// Core distance from a local point to the child shape, and the closest point on it; for
/// stickiness (Clavet §6.2). Returns false when the point is inside the core shape.
bool distanceToShape(const FixtureGeometry& g, const b2Vec2& p, float& distance, b2Vec2& closest);

/// True when a world point lies inside a polygon or circle fixture by more than depth [m].
bool insideByMore(const b2Fixture* f, const b2Vec2& worldPoint, float depth);

}  // namespace coupling
