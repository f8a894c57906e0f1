// A nozzle: spawns rows of particles across its mouth as the stream advances, one row per spacing.
#pragma once

#include <vector>

#include "fluid/world.h"

namespace fluid {

class ParticleStore;

struct Nozzle {
    NozzleDef def;
    float advanced = 0.0f;  ///< stream length since the last row [m]
    int emitted = 0;
    bool alive = true;

    /// Spawns the rows this substep's advance completes; positions are placed where the row would
    /// be after its share of the substep, so rows stay one spacing apart.
    void emit(ParticleStore& particles, float spacing, std::uint32_t color, double time, float dt);
};

}  // namespace fluid
