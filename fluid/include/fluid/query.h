// Callbacks and results of the World's spatial queries (World::queryAabb, queryCircle, queryPolygon,
// rayCastFirst, rayCastAll), in the style of Box2D's b2QueryCallback and b2RayCastCallback.
//
// Every query reports particle indices into the World's columns (positions(), velocities(), ...). They
// are valid only until the next step() or destroy call (both reorder the columns); keep idAt(index)
// for a particle you want to follow.
#pragma once

#include "fluid/math.h"

namespace fluid {

/// Receives the particles a shape query finds.
class ParticleQueryCallback {
public:
    virtual ~ParticleQueryCallback() = default;
    /// Called once per particle found, in increasing index order; return false to stop the query.
    virtual bool reportParticle(int index) = 0;
};

/// Where a ray (the segment p1 -> p2) enters a particle's disc (radius half a spacing).
struct ParticleRayHit {
    int index = -1;     ///< particle index, valid until the next step or destroy
    Vec2 point;         ///< entry point, p1 + fraction * (p2 - p1) [m]
    Vec2 normal;        ///< unit outward normal of the disc at point; -direction for a ray starting inside
    float fraction = 0; ///< position of the hit along the segment, in [0, 1] [-]
};

/// Receives every disc a ray enters.
class ParticleRayCallback {
public:
    virtual ~ParticleRayCallback() = default;
    /// Called once per hit disc, in increasing fraction (ties in increasing index); return false to stop.
    virtual bool reportHit(const ParticleRayHit& hit) = 0;
};

}  // namespace fluid
