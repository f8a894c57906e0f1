// An emitter's run-time state: particles owed at its rate, and its place in the low-discrepancy
// sequence that spreads spawn points over the region.
#pragma once

#include <cstdint>
#include <vector>

#include "fluid/emitter_def.h"

namespace fluid {

class ParticleStore;

struct Emitter {
    EmitterDef def;
    double owed = 0.0;          ///< particles due but not yet spawned (fraction carried over)
    std::uint64_t sequence = 0; ///< next index of the R2 sequence
    int emitted = 0;
    bool alive = true;

    /// Spawns this substep's share of the rate, at most `capacity` particles; returns how many it
    /// spawned. Points closer than half a spacing to a particle are skipped (and not retried).
    int emit(ParticleStore& particles, float spacing, std::uint32_t color, double time, float dt, int capacity);

    /// Point n of the R2 sequence (Roberts 2018, the plastic-number generalisation of the golden ratio
    /// sequence) mapped into the region: evenly spread for any number of points, and repeatable.
    Vec2 point(std::uint64_t n) const;

private:
    std::vector<int> nearby_;  // scratch: particles near the region
};

}  // namespace fluid
