// Mean height of a resting pool's free surface, for measures taken against depth.
#pragma once

#include <fluid/world.h>

#include "scenes/scene_bounds.h"

namespace scenes {

/// Mean free-surface height [m]: the tank is cut into columns one interaction radius wide; in each
/// column that holds particles, the highest particle plus half a spacing (its radius) is the surface;
/// the result is the mean over those columns. Particles outside the tank are ignored. NaN if none.
double meanFreeSurfaceHeight(const fluid::World& world, const SceneBounds& bounds);

}  // namespace scenes
