// Mechanical energy of a scene: the fluid's particles and the b2World's dynamic bodies, kinetic plus
// gravitational potential above a reference height, plus what the springs store. The stress benchmark watches it: Clavet's scheme
// only dissipates, so once nothing does work on the system its energy may never grow.
#pragma once

#include <fluid/world.h>

class b2World;

namespace scenes {

/// Energy per unit depth (2D) [J/m].
struct Energy {
    double fluidKinetic = 0.0;    ///< sum 1/2 m v^2 over the particles
    double fluidPotential = 0.0;  ///< sum m g (y - reference)
    double bodyKinetic = 0.0;     ///< sum 1/2 m v^2 + 1/2 I w^2 over the dynamic bodies
    double bodyPotential = 0.0;   ///< sum m g (y_centre - reference) over the dynamic bodies
    double springs = 0.0;         ///< stored in stretched and compressed springs (World::computeSpringEnergy)

    double kinetic() const { return fluidKinetic + bodyKinetic; }
    double total() const {
        return fluidKinetic + fluidPotential + bodyKinetic + bodyPotential + springs;
    }
};

/// The energy of the fluid and, when box2d is given, its dynamic bodies, with gravity g [m/s^2] (its
/// magnitude, pointing down -y) and potential energy measured from height reference [m]. Positions are
/// the world's local ones. Non-finite particles make the result non-finite.
Energy measureEnergy(const fluid::World& world, const b2World* box2d, double g, double reference);

}  // namespace scenes
