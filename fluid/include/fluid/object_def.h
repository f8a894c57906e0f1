// Definitions of spring-held objects (Clavet et al. 2005 §5): elastic (jelly) and plastic (dough)
// bodies made of particles of a material, with springs between neighbours fixed at creation.
#pragma once

#include <cstdint>

#include "fluid/material_def.h"
#include "fluid/math.h"

namespace fluid {

/// Handle of an object; stays valid until destroyObject (then calls on it fail with an error).
using ObjectId = std::int32_t;

/// How an object's springs behave.
enum class ObjectKind : std::uint8_t {
    elastic,  ///< rest lengths fixed at creation: the object wobbles and returns to its shape
    plastic,  ///< rest lengths creep towards the current length past the yield ratio: dents stay
};

/// An object: a lattice fill of a shape whose particles within the interaction radius of each other
/// are joined by springs (Clavet §5.1, Algorithm 3, without the (1 - L/h) factor of viscoelastic
/// springs: an object's springs pull with stiffness * (L - r) whatever their length).
struct ObjectDef {
    ObjectKind kind = ObjectKind::elastic;
    /// Material of the particles (pressure, viscosity, collisions as for any particle).
    MaterialId material = 0;
    /// Stiffness as the object's Young's modulus over its density, E / rho [m^2/s^2] (the square of its
    /// elastic wave speed), so that an object behaves the same at any particle spacing: a block of
    /// height H resting on the floor sags by a strain of about g H / (2 stiffness). Each spring gets
    /// k_spring = stiffness / (C s^2) [1/s^2] (C from the rest lattice, 10.4 at h = 2.5 s) and moves its
    /// ends by dt^2 k_spring (L - r) per substep, half to each.
    float stiffness = 60.0f;
    /// Plastic objects: strain |r - L| / L beyond which the rest length yields (Clavet's gamma) [-], in [0, 1).
    float yieldRatio = 0.05f;
    /// Plastic objects: rate at which the rest length follows the strain past the yield (Clavet's alpha) [1/s].
    float plasticity = 4.0f;
    /// A spring stretched beyond breakRatio times its rest length breaks (tearable jelly); 0 = never [-].
    float breakRatio = 0.0f;
    /// Initial velocity of the object's particles [m/s].
    Vec2 velocity;
    /// Particle colour, 0xAARRGGBB; 0 = the material's.
    std::uint32_t color = 0;
};

/// What an object is now.
struct ObjectInfo {
    int particleCount = 0;
    int springCount = 0;
    Vec2 centerOfMass;    ///< [m]
    Vec2 linearVelocity;  ///< mass-weighted mean velocity [m/s]
};

}  // namespace fluid
