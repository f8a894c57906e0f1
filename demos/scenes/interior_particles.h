// Which particles are interior (DESIGN.md "Measures"): more than one interaction radius h from the free
// surface, from every wall of the scene's tank and from the scene's bodies. Shared by the density error
// and the hydrostatic fit.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <fluid/world.h>

#include "scenes/scene_bounds.h"

namespace scenes {

/// A particle is a surface particle when its kernel density is below this fraction of its material's rho0.
inline constexpr float kSurfaceDensityFraction = 0.8f;

/// Per-particle classification of one state, indexed like the world's columns at the time it was made.
struct InteriorSet {
    std::vector<float> densities;      ///< rho_i from World::computeDensities [-]
    std::vector<float> restDensities;  ///< rho0 of each particle's material [-]
    std::vector<std::uint8_t> surface; ///< 1: rho_i < kSurfaceDensityFraction * rho0
    std::vector<std::uint8_t> interior;///< 1: no surface particle within h, more than h from every wall
    int interiorCount = 0;
    int surfaceCount = 0;
};

/// Whether a point lies within a distance [m] of a solid body (or inside one); empty = no bodies.
using NearSolidTest = std::function<bool(fluid::Vec2 point, float distance)>;

/// Classifies every particle of world's current state. The surface particles go into a bucket grid of
/// cell size h (sorted cell keys, so any coordinate range works); each candidate looks at 3x3 cells.
/// With nearSolid, a particle within h of a body is not interior either. Non-finite particles are
/// neither surface nor interior.
void classifyInterior(const fluid::World& world, const SceneBounds& bounds, InteriorSet& out,
                      const NearSolidTest& nearSolid = {});

}  // namespace scenes
