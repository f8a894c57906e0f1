// Pouring fluid with the mouse: a few particles per frame on a fixed small lattice at the cursor.
#pragma once

#include <fluid/world.h>

#include "scenes/scene.h"

namespace viewer {

/// Sites of the pour pattern: a kPourSide x kPourSide square lattice one spacing apart, centred on the cursor.
inline constexpr int kPourSide = 3;

/// Creates particles of material 0 (at rest) on the pour lattice around point [m, local]. A site is
/// skipped when it lies less than half a spacing inside the scene's tank, within half a spacing of a
/// Box2D fixture, or closer than 0.9 spacing to an existing particle (so holding the button never
/// stacks particles on top of each other). Returns how many were created; 0 in a world without materials.
int pourFluid(scenes::Scene& scene, fluid::Vec2 point);

}  // namespace viewer
