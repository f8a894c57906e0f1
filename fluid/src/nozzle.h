// A nozzle: spawns rows of particles across its mouth as the stream advances, one row per spacing.
#pragma once

#include <vector>

#include "fluid/world.h"

namespace fluid {

class NeighborGrid;
class ParticleStore;

struct Nozzle {
    NozzleDef def;
    float advanced = 0.0f;  ///< stream length since the last row [m]
    int emitted = 0;
    bool alive = true;

    /// Spawns the rows this substep's advance completes; positions are placed where the row would
    /// be after its share of the substep, so rows stay one spacing apart. A spot with a particle
    /// closer than half a spacing (fluid piled up at the mouth) is skipped: spawning on top of it would
    /// kick both apart. grid: the last substep's grid over the particles (may be stale by a substep).
    /// At most `capacity` particles are spawned (the world's particle limit); returns how many.
    int emit(ParticleStore& particles, const NeighborGrid& grid, float spacing, std::uint32_t color, double time,
             float dt, int capacity);

private:
    std::vector<int> nearby_;  // scratch: particles near the mouth
};

}  // namespace fluid
