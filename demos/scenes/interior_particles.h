// Which particles are interior (DESIGN.md "Measures"): more than one interaction radius h from the free
// surface and from every wall of the scene's tank. Shared by the density error and the hydrostatic fit.
#pragma once

#include <cstdint>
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

/// Classifies every particle of world's current state. The surface particles go into a bucket grid of
/// cell size h (sorted cell keys, so any coordinate range works); each candidate looks at 3x3 cells.
/// Non-finite particles are neither surface nor interior.
void classifyInterior(const fluid::World& world, const SceneBounds& bounds, InteriorSet& out);

}  // namespace scenes
