// Box2D helpers shared by the scenes with bodies: the static tank body, body counts, and the distance
// from a point to the world's fixtures (by Box2D's own GJK routine, no hand-made geometry).
#pragma once

#include <cstdint>

#include <fluid/material_def.h>

#include <box2d/box2d.h>
#include <fluid/math.h>

namespace scenes {

/// Dynamic plus kinematic bodies of world.
int countMovingBodies(const b2World& world);

/// Whether point lies within `distance` [m] of a non-sensor fixture of world, or inside one. Polygon and
/// circle radii count (a polygon's surface is its skin, b2_polygonRadius outside its vertices).
bool nearFixture(const b2World& world, const b2Vec2& point, float distance);

/// Collision category of the static tank walls. The scenes' fluid materials leave it out of their
/// mask: the fluid's own container holds the fluid (cheaper, and exact), the Box2D walls hold the
/// bodies, and a particle never counts the same wall twice.
inline constexpr std::uint16_t kTankCategory = 0x8000;

/// Adds to world a static body holding the floor and the two side walls of an open-topped tank: polygon
/// boxes `thickness` [m] thick whose inner faces are tank's bottom, left and right faces (the side walls
/// reach tank.upper.y), in collision category kTankCategory. Returns the body.
b2Body* createStaticTank(b2World& world, const fluid::Aabb& tank, float thickness);

/// Water (default material) that does not collide with the static tank's fixtures (kTankCategory).
inline fluid::MaterialDef waterIgnoringTank() {
    fluid::MaterialDef water;
    water.maskBits = static_cast<std::uint16_t>(0xFFFFu & ~unsigned(kTankCategory));
    return water;
}

}  // namespace scenes
