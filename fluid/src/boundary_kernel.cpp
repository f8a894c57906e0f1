// Tabulated kernel sums of a solid half-plane of virtual particles; see boundary_kernel.h.
#include "boundary_kernel.h"

#include <algorithm>
#include <cmath>

#include "hex_lattice.h"

namespace fluid {
namespace {
constexpr int kTableSize = 128;
constexpr int kSamplesAlong = 400;  // midpoint rule along the surface
}  // namespace

void BoundaryKernel::build(float spacing, float radius) {
    // Virtual particles on the triangular rest lattice (hex_lattice.h): rows rowPitch s apart, the first
    // half a row below the surface, 1 / (sitePitch s) particles per unit length along each row.
    const double s = spacing, h = radius, rows = HexLattice::rowPitch() * s, perLength = 1.0 / (HexLattice::sitePitch() * s);
    reach_ = static_cast<float>(h - 0.5 * rows);
    table_.assign(kTableSize + 1, Weights{});
    inverseStep_ = kTableSize / reach_;
    for (int k = 0; k <= kTableSize; ++k) {
        const double d = reach_ * k / kTableSize;
        double w[4] = {0, 0, 0, 0};
        for (int row = 0;; ++row) {
            const double y = d + 0.5 * rows + row * rows;  // depth of the virtual row below the particle
            if (y >= h) break;
            const double half = std::sqrt(h * h - y * y);
            const double dx = 2.0 * half / kSamplesAlong;
            for (int j = 0; j < kSamplesAlong; ++j) {
                const double x = -half + (j + 0.5) * dx;
                const double r = std::sqrt(x * x + y * y);
                const double u = 1.0 - r / h;
                const double weight = dx * perLength;
                w[0] += weight * u * u;
                w[1] += weight * u * u * u;
                w[2] += weight * u * (y / r);
                w[3] += weight * u * u * (y / r);
            }
        }
        table_[k] = Weights{float(w[0]), float(w[1]), float(w[2]), float(w[3])};
    }
}

BoundaryKernel::Weights BoundaryKernel::at(float distance) const {
    const float t = std::max(distance, 0.0f) * inverseStep_;
    if (!(t < float(kTableSize))) return Weights{};
    const int k = static_cast<int>(t);
    const float f = t - float(k);
    const Weights& a = table_[k];
    const Weights& b = table_[k + 1];
    return Weights{a.density + f * (b.density - a.density), a.nearDensity + f * (b.nearDensity - a.nearDensity),
                   a.push + f * (b.push - a.push), a.nearPush + f * (b.nearPush - a.nearPush)};
}

}  // namespace fluid
