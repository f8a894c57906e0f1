// The triangular ("hexagonal") lattice every fill uses, and the rest state the kernel sums and the
// boundary tables are computed for. Each site has area s^2 (s the world's spacing), so a fill of area A
// holds about A / s^2 particles; rows are kRowPitch s apart, sites along a row kSitePitch s, and every
// other row is shifted by half a site. Why not a square lattice: under Clavet's pressure a square
// packing is unstable and rearranges after a fill is spawned, releasing energy (measured in a 2 m dam
// column at 4x stiffness: +1.5-2.6% of its energy in 0.05 s); the triangular packing is the one the
// fluid settles into, so a fresh fill starts at rest.
#pragma once

#include <cmath>

namespace fluid {

struct HexLattice {
    /// Row pitch over spacing: sqrt(sqrt(3) / 2), so that kRowPitch * kSitePitch = 1.
    static double rowPitch() { return std::sqrt(std::sqrt(3.0) / 2.0); }
    /// Site pitch along a row over spacing.
    static double sitePitch() { return 1.0 / rowPitch(); }
    /// Offset of site (i, j) in units of the spacing: row j is shifted half a site when odd.
    static void site(long i, long j, double& x, double& y) {
        x = (double(i) + ((j % 2 != 0) ? 0.5 : 0.0)) * sitePitch();
        y = double(j) * rowPitch();
    }
};

}  // namespace fluid
