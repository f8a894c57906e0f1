// The stable handle of a particle.
#pragma once

#include <cstdint>

namespace fluid {

/// Stable handle of a particle: valid until the particle is destroyed (then World::indexOf returns -1).
struct ParticleId {
    std::uint32_t slot = 0xffffffffu;
    std::uint32_t generation = 0;
};

}  // namespace fluid
