// Mechanical energy of fluid and bodies (see energy.h).
#include "scenes/energy.h"

#include <box2d/box2d.h>

namespace scenes {

Energy measureEnergy(const fluid::World& world, const b2World* box2d, double g, double reference) {
    Energy e;
    const fluid::Vec2* x = world.positions();
    const fluid::Vec2* v = world.velocities();
    const fluid::MaterialId* material = world.materials();
    for (int i = 0; i < world.particleCount(); ++i) {
        const double m = world.particleMass(material[i]);
        e.fluidKinetic += 0.5 * m * (double(v[i].x) * v[i].x + double(v[i].y) * v[i].y);
        e.fluidPotential += m * g * (double(x[i].y) - reference);
    }
    e.springs = world.computeSpringEnergy();
    if (!box2d) return e;
    for (const b2Body* body = box2d->GetBodyList(); body; body = body->GetNext()) {
        if (body->GetType() != b2_dynamicBody) continue;
        const double m = body->GetMass();
        const b2Vec2 u = body->GetLinearVelocity();
        const double w = body->GetAngularVelocity();
        // GetInertia() is about the body origin; the kinetic energy of rotation needs it about the centre.
        const double centreInertia = body->GetInertia() - m * double(body->GetLocalCenter().LengthSquared());
        e.bodyKinetic += 0.5 * m * (double(u.x) * u.x + double(u.y) * u.y) + 0.5 * centreInertia * w * w;
        e.bodyPotential += m * g * (double(body->GetWorldCenter().y) - reference);
    }
    return e;
}

}  // namespace scenes
