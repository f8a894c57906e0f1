// World::computeSpringEnergy: the potential behind the springs (see world.h).
//
// Springs (Clavet §5.1, Algorithm 3): the ends of a spring move apart by dt^2 k_eff (L - r) in all, split
// by inverse mass, so the pair is a spring of constant mu k_eff on its relative coordinate, mu the
// reduced mass: E = mu k_eff (r - L)^2 / 2, with k_eff = k (1 - L/h) for viscoelastic springs and k for
// object springs.
#include "fluid/world.h"
#include "material_table.h"
#include "world_impl.h"

namespace fluid {

double World::computeSpringEnergy() const {
    const Impl& w = *impl_;
    const MaterialTable& mt = w.materials;
    const ParticleStore& p = w.particles;
    const SpringStore& s = w.springs;
    double energy = 0.0;
    for (int k = 0; k < s.size(); ++k) {
        const int a = p.indexOfSlot(s.slotA[k]);
        const int b = p.indexOfSlot(s.slotB[k]);
        const double ma = mt.mass[p.material[a]], mb = mt.mass[p.material[b]];
        const double r = length(p.position[b] - p.position[a]);
        const double rest = s.rest[k];
        const double kEffective =
            double(s.stiffness[k]) * (s.kind[k] == SpringKind::viscoelastic ? 1.0 - rest / w.radius : 1.0);
        energy += 0.5 * (ma * mb / (ma + mb)) * kEffective * (r - rest) * (r - rest);
    }
    return energy;
}

}  // namespace fluid
