// Where particles come from and go to, besides the game's own create and destroy calls: emitters,
// nozzles, sinks, lifetimes and the world's particle limit (WorldDef::maxParticles).
#pragma once

#include "world_impl.h"

namespace fluid {

/// How many of `wanted` new particles may be created now. Under ParticleLimitPolicy::destroyOldest the
/// oldest particles are destroyed first to make room (never more than the limit can hold).
int makeRoomFor(World::Impl& w, int wanted);

/// Gives particles [first, particleCount) the lifetime from now (no-op for 0 = forever).
void setLifetimes(World::Impl& w, int first, float lifetime);

/// Destroys the particles whose lifetime has run out (DestructionReason::lifetime).
void expireParticles(World::Impl& w);

/// The emit pass: nozzles and emitters spawn within the particle limit, then sinks drain
/// (DestructionReason::sink) and, under destroyOldest, the oldest particles over the limit go.
void emitAndDrain(World::Impl& w, float dt);

/// Adds the forces the game applied since the last step to the velocities (a = F/m over dt).
void applyPendingForces(World::Impl& w, float dt);

}  // namespace fluid
