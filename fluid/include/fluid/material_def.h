// Definition of a fluid material (Clavet et al. 2005 parameters in SI units), validated on creation.
#pragma once

#include <cstdint>

namespace fluid {

/// Index of a material in its world, returned by World::createMaterial.
using MaterialId = std::uint16_t;

/// A fluid material. Several materials can share a world; a pair of particles of different materials
/// mixes their parameters as documented on each field ("pair:").
struct MaterialDef {
    /// Mass per area of the fluid [kg/m^2] (2D). Particle mass = density * spacing^2. It is the mass the
    /// Box2D coupling sees; it does not enter the fluid's own pressure (which uses restDensity).
    /// Pair: the relaxation displacement is split between two particles in inverse proportion to mass.
    float density = 1000.0f;

    /// Pressure stiffness k of Clavet's P = k (rho - rho0) [m/s^2]. 0 = automatic: the stiffness that
    /// keeps the mean compression of the deepest fluid column at SolverDef::targetDensityError, from
    /// the compression law in docs (recomputed every step from the measured fluid depth).
    /// Each particle's pressure uses its own material's stiffness (no pair mix needed).
    float stiffness = 0.0f;

    /// Near-pressure stiffness as a fraction of stiffness: kNear = nearStiffnessRatio * k [-].
    /// Near-pressure only repels; it gives surface tension and stops clustering (Clavet §4).
    float nearStiffnessRatio = 0.2f;

    /// Density the fluid rests at, as Clavet's dimensionless kernel sum (not kg/m^2). 0 = that of the
    /// triangular rest lattice at the world's spacing (one particle per spacing^2). The pressure's zero
    /// point, Clavet's rho0, is set above it by the near-pressure offset so that the fluid really rests there (World::pressureRestDensity).
    float restDensity = 0.0f;

    /// Cohesion: how much of Clavet's negative pressure (surface tension) the fluid keeps, in [0, 1].
    /// 1 = the paper's P = k (rho - rho0) at any density; 0 = no particle pulls on its neighbours more
    /// than the rest state needs (its virial pressure P + (B/A) PNear stays >= 0). Water at Box2D's
    /// scale has next to no surface tension: with 1 the surface acts as a membrane that holds floating
    /// bodies up (a crate of density ratio 0.7 floated 0.27 too high); with 0 a dam break's front runs
    /// about 15% ahead of the experiment instead of 8% (docs/solver.md).
    float cohesion = 1.0f;

    /// Linear viscosity sigma of Clavet §5.3 [1/s]. Pair: arithmetic mean of the two materials.
    float viscositySigma = 0.0f;

    /// Quadratic viscosity beta of Clavet §5.3 [1/m]; a small value stops fast particles
    /// interpenetrating. Pair: arithmetic mean of the two materials.
    float viscosityBeta = 0.0f;

    /// Viscoelastic springs (Clavet §5.2, Algorithm 4): stiffness of the springs that form between
    /// neighbouring particles of this material (and of the same object, or none), as a modulus over
    /// density [m^2/s^2] like ObjectDef::stiffness (resolution-independent); 0 = no springs (a plain
    /// fluid). Goo and slime use it.
    float springStiffness = 0.0f;
    /// Yield ratio gamma of viscoelastic springs in stretch [-], in [0, 1).
    float yieldRatio = 0.1f;
    /// Plasticity alpha of viscoelastic springs in stretch [1/s].
    float plasticity = 0.3f;
    /// Let viscoelastic springs also join particles of different objects (or an object and loose
    /// particles); by default springs never cross an object's boundary.
    bool springsAcrossObjects = false;
    /// Yield ratio and plasticity in compression; a negative value = the stretch value.
    float yieldRatioCompression = -1.0f;
    float plasticityCompression = -1.0f;

    /// Coulomb friction coefficient against container walls [-]; combined with the container's as
    /// sqrt(a * b), as Box2D mixes fixture friction.
    float friction = 1.0f;

    /// Restitution of particle-solid contacts (Box2D bodies) [-]: 0 = the normal relative velocity is
    /// removed (Clavet §6), 1 = it is reflected.
    float restitution = 0.0f;

    /// Stickiness k_stick of Clavet §6.2 [m/s^2]: particles within stickDistance of a solid's surface
    /// are drawn to it by dt k_stick d (1 - d / d_stick). 0 = no stickiness.
    float stickiness = 0.0f;
    /// d_stick of Clavet §6.2 [m]; 0 = one particle spacing.
    float stickDistance = 0.0f;

    /// Box2D-style collision filter against solids: a particle and a fixture collide when their groups
    /// are equal and positive, or (groups differ or are 0 and) each one's mask has the other's category
    /// bit; equal negative groups never collide. Same rules as b2Filter.
    std::uint16_t categoryBits = 0x0001;
    std::uint16_t maskBits = 0xFFFF;
    std::int16_t groupIndex = 0;

    /// Particle-body contact begin/end events for this material's particles
    /// (CoupledWorld::contactBeginEvents, contactEndEvents); off = the coupling records nothing for them.
    bool reportContacts = false;

    /// Default particle colour, 0xAARRGGBB.
    std::uint32_t color = 0xff3080ffu;

    /// Factor on the world's gravity for this material's particles [-] (0 = weightless, -1 = rises).
    float gravityScale = 1.0f;
    /// Colour mixing rate between touching particles [1/s] (LiquidFun's colour mixing): each step a
    /// pair within h moves its colours toward each other by min(1, dt rate (1 - r/h)) of the
    /// difference, rate the mean of the pair's. 0 = colours never change (the pass is skipped).
    float colorMixing = 0.0f;
};

}  // namespace fluid
