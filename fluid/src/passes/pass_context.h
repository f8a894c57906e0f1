// What every solver pass of one substep reads: the particle columns, the neighbour grid, the
// materials and the substep's constants. Scratch buffers are not here: each pass owns its own.
#pragma once

#include "fluid/world_def.h"

namespace fluid {

class BoundaryKernel;
struct BoundarySamples;
class MaterialTable;
class NeighborGrid;
class ParticleStore;

struct PassContext {
    ParticleStore& particles;
    const NeighborGrid& grid;
    const MaterialTable& materials;
    const WorldDef& def;
    float dt = 0.0f;        ///< substep length [s]
    float radius = 0.0f;    ///< interaction radius h [m]
    float spacing = 0.0f;   ///< particle spacing [m]
    BoundarySamples* boundaries = nullptr;       ///< walls and solids near particles (may be empty)
    const BoundaryKernel* boundaryKernel = nullptr;
};

}  // namespace fluid
