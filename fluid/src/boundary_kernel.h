// Clavet's kernel sums over a solid treated as fluid at rest: virtual particles on a lattice of the
// world's spacing behind a flat surface, the first row half a spacing in (where a wall's fluid
// neighbours sit at rest), smeared along the surface. Tabulated against the particle's distance
// from the surface.
#pragma once

#include <vector>

namespace fluid {

class BoundaryKernel {
public:
    /// What the solid adds to one particle at a given distance from its surface.
    struct Weights {
        float density = 0.0f;      ///< sum (1 - q)^2 over virtual particles [-]
        float nearDensity = 0.0f;  ///< sum (1 - q)^3 [-]
        float push = 0.0f;         ///< sum (1 - q) n_y: normal displacement per unit pressure and dt^2 [-]
        float nearPush = 0.0f;     ///< sum (1 - q)^2 n_y [-]
    };

    /// Tabulates the weights for a spacing and interaction radius [m].
    void build(float spacing, float radius);
    /// Interpolated weights at a distance [m] (clamped at 0 inside, zero beyond reach()).
    Weights at(float distance) const;
    /// Distance beyond which no virtual particle lies within the interaction radius [m].
    float reach() const { return reach_; }

private:
    std::vector<Weights> table_;
    float reach_ = 0.0f;
    float inverseStep_ = 0.0f;
};

}  // namespace fluid
