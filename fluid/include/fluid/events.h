// Events a World reports after a step: the particles it destroyed, and why.
#pragma once

#include <cstdint>

#include "fluid/math.h"
#include "fluid/particle_id.h"

namespace fluid {

/// Why a particle was destroyed.
enum class DestructionReason : std::uint8_t {
    user,       ///< a destroy call of the game (destroyParticle, destroyParticlesIn..., destroyObject)
    lifetime,   ///< its lifetime ran out
    sink,       ///< it entered a sink
    limit,      ///< WorldDef::maxParticles was reached under ParticleLimitPolicy::destroyOldest
    solid,      ///< a solid found it deep inside itself (spawned there)
    nonFinite,  ///< its state became non-finite (numerical blow-up)
};

/// A destroyed particle. Its handle no longer resolves (indexOf returns -1); position and user data
/// are as they were just before it was destroyed.
struct DestructionEvent {
    ParticleId id;                 ///< the destroyed particle's handle
    std::uint64_t userData = 0;
    Vec2 position;
    DestructionReason reason = DestructionReason::user;
};

}  // namespace fluid
