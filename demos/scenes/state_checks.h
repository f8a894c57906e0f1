// Whole-state checks every scene takes after every step: particles outside the declared bounds, the
// fastest particle, and whether every position and velocity is finite.
#pragma once

#include <fluid/world.h>

#include "scenes/scene_bounds.h"

namespace scenes {

/// Particles outside bounds.escapeBox() (a non-finite position counts as outside). A particle resting on
/// a wall may sit a rounding error beyond its face, so the box is grown by 1e-5 of its larger side.
int countEscaped(const fluid::World& world, const SceneBounds& bounds);

/// Largest particle speed [m/s]; 0 without particles; NaN if some velocity is not finite.
float maxSpeed(const fluid::World& world);

/// True when every particle position and velocity is finite.
bool allFinite(const fluid::World& world);

}  // namespace scenes
