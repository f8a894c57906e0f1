// Debug drawing in the spirit of Box2D's b2Draw: the world hands its particles, springs and (through
// the coupling) particle-body contacts to a renderer the game implements. Nothing here allocates or
// keeps a pointer; every call happens inside World::debugDraw (or CoupledWorld::debugDraw).
#pragma once

#include <cstdint>

#include "fluid/math.h"

namespace fluid {

/// What World::debugDraw and CoupledWorld::debugDraw draw; combine with |.
enum DebugDrawFlags : std::uint32_t {
    kDrawParticles = 1u << 0,  ///< every particle, as a disc of half a spacing
    kDrawSprings = 1u << 1,    ///< every spring, as a segment between its ends
    kDrawContacts = 1u << 2,   ///< the last step's particle-body contacts (coupling only)
    kDrawContainer = 1u << 3,  ///< the static container's walls, if enabled
    kDrawAll = 0xffffffffu,
};

/// The renderer a game implements. Colours are 0xAARRGGBB. Positions are the world's local
/// coordinates [m] (World::toGlobal converts them).
class DebugDraw {
public:
    virtual ~DebugDraw() = default;
    /// A batch of particles: count discs of the given radius [m], positions and colours count long
    /// (colours already resolved: a particle's own colour, or its material's).
    virtual void drawParticles(const Vec2* positions, const std::uint32_t* colors, int count, float radius) = 0;
    /// A segment, e.g. a spring or a container wall.
    virtual void drawSegment(Vec2 a, Vec2 b, std::uint32_t color) = 0;
    /// A point with a normal, e.g. a particle-body contact; normal is unit length, pointing out of the body.
    virtual void drawContact(Vec2 point, Vec2 normal, std::uint32_t color) = 0;
};

}  // namespace fluid
