// Hydrostatic fit (DESIGN.md "Measures"): the pressure the method applies, over interior particles
// binned by depth below the mean free surface, fitted linearly against depth.
#pragma once

#include <vector>

#include <fluid/world.h>

#include "scenes/interior_particles.h"
#include "scenes/linear_fit.h"
#include "scenes/scene_bounds.h"

namespace scenes {

/// One depth bin of interior particles.
struct DepthBin {
    double depth = 0.0;     ///< mean depth of its particles below the surface [m]
    double pressure = 0.0;  ///< mean of World::computePressures over its particles [m/s^2]
    int particles = 0;
};

struct HydrostaticFit {
    double surfaceHeight = 0.0;  ///< mean free-surface height [m] (free_surface.h)
    std::vector<DepthBin> bins;  ///< bins of width h, shallowest first, empty ones left out
    LinearFit fit;               ///< bin mean pressure against bin mean depth: slope [1/s^2], R^2
    int particles = 0;           ///< interior particles used
};

/// Fits the current state's pressure against depth over the particles `interior` marks (made from the
/// same state by classifyInterior).
HydrostaticFit fitHydrostatic(const fluid::World& world, const SceneBounds& bounds, const InteriorSet& interior);

}  // namespace scenes
