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
class RowPipeline;
class TaskSystem;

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
    float springScale = 0.0f;      ///< k_spring per unit of material springStiffness [1/(m^2)]
    float springCap = 0.0f;        ///< largest k_spring a substep of this length takes stably [1/s^2]
    float nearToPressure = 0.0f;   ///< lattice B / A: weight of PNear in the virial pressure P + (B/A) PNear
    TaskSystem* tasks = nullptr;   ///< runs the parallel loops (never null during a step)
    RowPipeline* rows = nullptr;   ///< runs the Gauss-Seidel cell passes on tasks
};

}  // namespace fluid
